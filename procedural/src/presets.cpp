// Preset files {"pattern", "seed"?, "parameters"}: parsing, listing a folder, lookup by name;
// the solid presets' shipped folder.

#include <algorithm>
#include <fstream>
#include <system_error>

#include "texgen/core/data_directory.hpp"
#include "texgen/core/error.hpp"
#include "texgen/procedural/solid.hpp"

namespace texgen::procedural {
namespace {

const char* const kPresetForm =
    "expected {\"pattern\": \"<name>\", \"seed\": N (optional), \"parameters\": {...}}";

nlohmann::json read_json_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw core::Error("preset " + path.string(), "cannot open the file for reading");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for 1e400
    throw core::Error("preset " + path.string(), std::string("invalid JSON: ") + e.what());
  }
}

}  // namespace

Preset parse_preset(const nlohmann::json& preset, const std::string& context) {
  if (!preset.is_object()) throw core::Error(context, kPresetForm);
  for (auto it = preset.begin(); it != preset.end(); ++it) {
    if (it.key() != "pattern" && it.key() != "seed" && it.key() != "parameters") {
      throw core::Error(context, "unknown key \"" + it.key() + "\"; " + kPresetForm);
    }
  }
  Preset result;
  if (!preset.contains("pattern") || !preset["pattern"].is_string()) {
    throw core::Error(context, std::string("missing or non-string \"pattern\"; ") + kPresetForm);
  }
  result.pattern = preset["pattern"].get<std::string>();
  if (preset.contains("seed")) {
    const nlohmann::json& seed = preset["seed"];
    if (!seed.is_number_integer() || (!seed.is_number_unsigned() && seed.get<std::int64_t>() < 0)) {
      throw core::Error(context, "\"seed\" = " + seed.dump() +
                                     " is not a whole number in 0..18446744073709551615");
    }
    result.seed = seed.get<std::uint64_t>();
  }
  if (preset.contains("parameters")) {
    if (!preset["parameters"].is_object()) {
      throw core::Error(context,
                        "\"parameters\" is not a JSON object; " + std::string(kPresetForm));
    }
    result.parameters = preset["parameters"];
  }
  return result;
}

std::filesystem::path solid_preset_directory() {
  return core::data_directory("presets/solid");
}

std::vector<std::string> preset_names(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

Preset load_preset(const std::string& name_or_path, const std::filesystem::path& folder) {
  std::filesystem::path path = name_or_path;
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    std::string stem = name_or_path;
    if (path.extension() == ".json") stem = path.stem().string();
    path = folder / (stem + ".json");
    if (name_or_path.find('/') != std::string::npos ||
        !std::filesystem::is_regular_file(path, error)) {
      std::string names;
      for (const std::string& name : preset_names(folder))
        names += (names.empty() ? "" : ", ") + name;
      throw core::Error(
          "preset \"" + name_or_path + "\"",
          "no such file and no shipped preset of that name; shipped presets: " + names);
    }
  }
  return parse_preset(read_json_file(path), "preset " + path.string());
}

SolidPreset parse_solid_preset(const nlohmann::json& preset, const std::string& context) {
  return parse_preset(preset, context);
}

std::vector<std::string> solid_preset_names() {
  return preset_names(solid_preset_directory());
}

SolidPreset load_solid_preset(const std::string& name_or_path) {
  return load_preset(name_or_path, solid_preset_directory());
}

}  // namespace texgen::procedural
