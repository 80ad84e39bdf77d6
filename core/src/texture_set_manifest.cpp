// The manifest entries that describe a texture set's files.

#include "texture_set_manifest.hpp"

#include <charconv>
#include <fstream>
#include <sstream>

#include "texgen/core/error.hpp"

namespace texgen::core::detail {

namespace {

/// The double with the shortest decimal form that rounds to `value`: 0.002f -> 0.002, not
/// 0.0020000000949949026, so the manifest shows the amplitude as it was given.
double shortest_double(float value) {
  std::array<char, 32> text{};
  const auto result = std::to_chars(text.data(), text.data() + text.size(), value);
  double shortest = 0.0;
  std::from_chars(text.data(), result.ptr, shortest);
  return shortest;
}

}  // namespace

std::array<std::string, 4> texture_set_file_names(const std::string& name) {
  return {name + "_basecolor.png", name + "_height.png", name + "_normal.png",
          name + "_displacement.exr"};
}

nlohmann::json complete_manifest(const nlohmann::json& input, const std::string& name,
                                 float amplitude) {
  nlohmann::json manifest = input.is_object() ? input : nlohmann::json::object();
  const std::array<std::string, 4> files = texture_set_file_names(name);
  manifest["files"] = {{"basecolor", files[0]},
                       {"height", files[1]},
                       {"normal", files[2]},
                       {"displacement", files[3]}};
  manifest["color_spaces"] = {{"basecolor", "sRGB"},
                              {"height", "linear"},
                              {"normal", "linear"},
                              {"displacement", "linear"}};
  const double shortest = shortest_double(amplitude);
  manifest["height_encoding"] = {{"mid_level", 0.5},
                                 {"scale", 2.0 * shortest},
                                 {"amplitude", shortest},
                                 {"unit", "object units"}};
  manifest["normal_convention"] = "OpenGL (+X right, +Y up), tangent space";
  return manifest;
}

nlohmann::json read_manifest_file(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw Error(path.string(), "cannot open the texture set manifest");
  }
  std::ostringstream text;
  text << file.rdbuf();
  nlohmann::json manifest = nlohmann::json::parse(text.str(), nullptr, false);
  if (manifest.is_discarded()) {
    throw Error(path.string(), "the texture set manifest is not valid JSON");
  }
  if (!manifest.is_object()) {
    throw Error(path.string(), "the texture set manifest must be a JSON object");
  }
  return manifest;
}

}  // namespace texgen::core::detail
