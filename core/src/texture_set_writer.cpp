// write_texture_set: validates a texture set, encodes each map, writes every file under a
// temporary name and renames them all into place.

#include <unistd.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <system_error>
#include <vector>

#include <tbb/parallel_invoke.h>

#include "image_file.hpp"
#include "map_encoding.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/staged_files.hpp"
#include "texgen/core/text_file.hpp"
#include "texgen/core/texture_set.hpp"

namespace texgen::core {

namespace {

void check_map(const OIIO::ImageBuf& map, const char* which, int channels) {
  if (!map.initialized()) {
    throw Error(std::string("texture set ") + which + " map", "the map is empty");
  }
  if (map.nchannels() != channels) {
    throw Error(std::string("texture set ") + which + " map",
                "has " + std::to_string(map.nchannels()) + " channels, expected " +
                    std::to_string(channels));
  }
}

void check_texture_set(const TextureSet& set) {
  check_texture_set_name(set.name);
  check_map(set.basecolor, "basecolor", 3);
  check_map(set.height, "height", 1);
  check_map(set.normal, "normal", 3);
  const OIIO::ROI size = set.basecolor.roi();
  for (const OIIO::ImageBuf* map : {&set.height, &set.normal}) {
    if (map->roi().width() != size.width() || map->roi().height() != size.height()) {
      throw Error("texture set '" + set.name + "'", "its maps differ in size");
    }
  }
  if (!std::isfinite(set.height_amplitude) || set.height_amplitude < 0.0f) {
    throw Error(
        "texture set '" + set.name + "' height amplitude",
        "must be a finite number >= 0 (object units), got " + std::to_string(set.height_amplitude));
  }
}

/// The double with the shortest decimal form that rounds to `value`: 0.002f -> 0.002, not
/// 0.0020000000949949026, so the manifest shows the amplitude as it was given.
double shortest_double(float value) {
  std::array<char, 32> text{};
  const auto result = std::to_chars(text.data(), text.data() + text.size(), value);
  double shortest = 0.0;
  std::from_chars(text.data(), result.ptr, shortest);
  return shortest;
}

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

nlohmann::json complete_manifest(const TextureSet& set) {
  nlohmann::json manifest = set.manifest.is_object() ? set.manifest : nlohmann::json::object();
  manifest["files"] = {{"basecolor", set.name + "_basecolor.png"},
                       {"height", set.name + "_height.png"},
                       {"normal", set.name + "_normal.png"},
                       {"displacement", set.name + "_displacement.exr"}};
  manifest["color_spaces"] = {{"basecolor", "sRGB"},
                              {"height", "linear"},
                              {"normal", "linear"},
                              {"displacement", "linear"}};
  const double amplitude = shortest_double(set.height_amplitude);
  manifest["height_encoding"] = {{"mid_level", 0.5},
                                 {"scale", 2.0 * amplitude},
                                 {"amplitude", amplitude},
                                 {"unit", "object units"}};
  manifest["normal_convention"] = "OpenGL (+X right, +Y up), tangent space";
  return manifest;
}

}  // namespace

void check_texture_set_name(const std::string& name) {
  if (name.empty() || name == "." || name == ".." ||
      name.find_first_of(std::string("/\\\0", 3)) != std::string::npos) {
    throw Error("texture set name '" + name + "'",
                "must be a plain, non-empty file name without '/' or '\\'");
  }
}

void prepare_output_folder(const std::filesystem::path& dir) {
  std::error_code error;
  if (std::filesystem::exists(dir, error) && !std::filesystem::is_directory(dir, error)) {
    throw Error(dir.string(), "the output path exists and is not a folder");
  }
  std::filesystem::create_directories(dir, error);
  if (error) {
    throw Error(dir.string(), "cannot create the output folder: " + error.message());
  }
  if (access(dir.c_str(), W_OK | X_OK) != 0) {
    throw Error(dir.string(),
                std::string("cannot write in the output folder: ") + std::strerror(errno));
  }
}

void stage_texture_set(const TextureSet& set, StagedFiles& staged) {
  check_texture_set(set);

  using detail::ImageFileFormat;
  const ImageFileFormat srgb8{"png", OIIO::TypeDesc::UINT8, "sRGB"};
  const ImageFileFormat linear16{"png", OIIO::TypeDesc::UINT16, "Linear"};
  const ImageFileFormat linear8{"png", OIIO::TypeDesc::UINT8, "Linear"};
  const ImageFileFormat float32{"openexr", OIIO::TypeDesc::FLOAT, "Linear"};

  const auto start = std::chrono::steady_clock::now();
  struct MapFile {
    std::string name;
    std::filesystem::path temporary;
  };
  // Staged up front: StagedFiles is not thread-safe, the writes below run in parallel.
  std::vector<MapFile> files;
  for (const char* suffix : {"_basecolor.png", "_height.png", "_normal.png", "_displacement.exr"}) {
    const std::string name = set.name + suffix;
    files.push_back({name, staged.stage(name)});
  }
  const auto write_map = [&](const MapFile& file, const OIIO::ImageBuf& image,
                             const ImageFileFormat& format) {
    detail::write_image_file(image, file.temporary, format, staged.final_path(file.name));
  };
  // Each encoded map (8 or 16 bits) lives only while it is written.
  tbb::parallel_invoke(
      [&] { write_map(files[0], detail::encode_basecolor(set.basecolor), srgb8); },
      [&] {
        write_map(files[1], detail::encode_height_map(set.height, set.height_amplitude), linear16);
      },
      [&] { write_map(files[2], detail::encode_normal_map(set.normal), linear8); },
      [&] { write_map(files[3], set.height, float32); });

  nlohmann::json manifest = complete_manifest(set);
  if (!manifest["timings_ms"].is_object()) {
    manifest["timings_ms"] = nlohmann::json::object();
  }
  manifest["timings_ms"]["write_maps"] = milliseconds_since(start);
  const std::string manifest_name = set.name + ".json";
  const std::string manifest_text =
      manifest.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  detail::write_text_file(manifest_text, staged.stage(manifest_name, StagedRole::marker),
                          staged.final_path(manifest_name));
}

void write_texture_set(const TextureSet& set, const std::filesystem::path& dir) {
  check_texture_set(set);
  prepare_output_folder(dir);
  StagedFiles staged(dir);
  stage_texture_set(set, staged);
  staged.commit();
}

}  // namespace texgen::core
