#pragma once
// The file names of a texture set and the manifest entries every writer adds.

#include <array>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace texgen::core::detail {

/// `<name>_basecolor.png`, `_height.png`, `_normal.png`, `_displacement.exr`, in that order.
std::array<std::string, 4> texture_set_file_names(const std::string& name);

/// `manifest` (an object, or replaced by one) plus "files", "color_spaces",
/// "height_encoding" (for `amplitude` object units) and "normal_convention".
nlohmann::json complete_manifest(const nlohmann::json& manifest, const std::string& name,
                                 float amplitude);

/// The JSON object in the manifest file `path`. Throws core::Error naming the file when it
/// cannot be opened, is not JSON or is not an object.
nlohmann::json read_manifest_file(const std::filesystem::path& path);

}  // namespace texgen::core::detail
