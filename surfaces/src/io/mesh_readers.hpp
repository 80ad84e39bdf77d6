#pragma once
// One reader per format; mesh_import.cpp picks by extension. Each returns the file's raw
// content or throws core::Error(path, why). They check indices and truncation but leave
// non-finite coordinates and empty meshes to the caller.

#include <filesystem>

#include "texgen/surfaces/mesh/raw_mesh.hpp"

namespace texgen::surfaces::detail {

/// Wavefront OBJ (own parser: OpenMesh's drops repeated corners, misaligning uvs, and skips
/// unparsable vertex lines silently, which shifts every later index).
RawMesh read_obj(const std::filesystem::path& path);
/// ASCII OFF with the optional ST/C/N prefixes and '#' comments (own parser: OpenMesh's
/// trusts the header counts, so a bad header can make it loop for billions of faces).
RawMesh read_off(const std::filesystem::path& path);
/// PLY, ASCII and binary (own parser: OpenMesh's repeats the last face of a truncated ASCII
/// file and cannot report where a value is bad).
RawMesh read_ply(const std::filesystem::path& path);
/// STL (ASCII and binary) through OpenMesh IO, which merges identical corners (and drops
/// triangles whose corners merge).
RawMesh read_stl(const std::filesystem::path& path);
/// glTF 2.0, .gltf or .glb, through tinygltf.
RawMesh read_gltf(const std::filesystem::path& path);

}  // namespace texgen::surfaces::detail
