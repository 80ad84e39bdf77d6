#pragma once
// What a glTF may make us read besides itself: its buffer and image uris, checked before
// tinygltf opens any of them.

#include <filesystem>
#include <string_view>

namespace texgen::surfaces::detail {

/// The JSON text of a .gltf (all of `bytes`) or of a .glb (`binary`: its first chunk when
/// that is JSON, else empty).
std::string_view gltf_json_text(std::string_view bytes, bool binary);

/// Refuses (core::Error(path, ...), naming the uri) a buffer or image uri that is absolute,
/// leads outside the glTF file's folder (`..`, after percent-decoding and normalising
/// without touching the disk), or has a scheme other than a base64 `data:` tinygltf decodes
/// (`http:`, `file:`, ...). `bytes` is the whole file; for a .glb (`binary`) its JSON chunk
/// is read. When no JSON can be found or parsed, it returns and leaves that to tinygltf.
void check_gltf_uris(const std::filesystem::path& path, std::string_view bytes, bool binary);

}  // namespace texgen::surfaces::detail
