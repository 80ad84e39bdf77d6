#pragma once
/// \file
/// Reading meshes from files. Every failure is a core::Error whose subject is the file path
/// and whose reason says what is wrong (missing file, unknown extension, truncated or
/// malformed content, no faces, non-finite coordinates).

#include <filesystem>
#include <span>
#include <string_view>

#include "texgen/surfaces/mesh/raw_mesh.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces {

/// File extensions read_raw_mesh() understands, lower case with the dot:
/// .obj .off .ply .stl .gltf .glb (matched case-insensitively).
std::span<const std::string_view> supported_mesh_extensions();

/// Reads the file as it is: polygons stay polygons, non-manifold and degenerate faces stay,
/// non-finite coordinates are kept (so inspection can count them). Per-corner uvs come from
/// OBJ `vt`, PLY `texcoord` lists or vertex `u v`/`s t`, OFF `ST` and glTF TEXCOORD_0 (with
/// v flipped to the bottom-left origin). glTF vertices at identical positions within one
/// node are merged, so its split seams become uv seams on one surface.
/// Throws core::Error on a missing file, unknown extension, malformed or truncated content
/// (counts a file of its size cannot hold, a file larger than the machine's memory),
/// out-of-range indices, a file with no faces, or a glTF buffer or image uri that is not a
/// data: uri or a file inside the glTF's folder (absolute, `..`, http:, file:, ...).
RawMesh read_raw_mesh(const std::filesystem::path& path);

/// read_raw_mesh() + refusing non-finite coordinates + build_surface_mesh().
SurfaceMesh import_mesh(const std::filesystem::path& path);

}  // namespace texgen::surfaces
