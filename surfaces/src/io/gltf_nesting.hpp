#pragma once
// How deep a glTF's JSON nests, checked before tinygltf reads it: tinygltf turns the JSON
// into its own values recursively, so deep enough nesting (a few hundred KiB of `[`)
// overflows the stack.

#include <cstddef>
#include <filesystem>
#include <string_view>

namespace texgen::surfaces::detail {

/// Arrays and objects nested deeper than this are refused (real glTF files nest about 6
/// levels; `extras` may add some).
constexpr std::size_t kMaxGltfNesting = 256;

/// The deepest nesting of arrays and objects in JSON `text` (brackets inside strings do not
/// count). Linear in the text, whether or not it is valid JSON.
std::size_t json_nesting_depth(std::string_view text);

/// Refuses (core::Error naming `path`) a glTF whose JSON (`bytes` is the whole file; for a .glb,
/// `binary`, its JSON chunk) nests deeper than kMaxGltfNesting.
void check_gltf_nesting(const std::filesystem::path& path, std::string_view bytes, bool binary);

}  // namespace texgen::surfaces::detail
