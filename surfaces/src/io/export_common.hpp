#pragma once
// What the OBJ, glTF and PLY writers share: shortest round-trip number formatting, argument
// checks, the output order of vertices and safe unit normals.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "texgen/core/staged_files.hpp"
#include "texgen/surfaces/io/export.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces::detail {

/// Shortest decimal text that reads back as exactly `value` (std::to_chars).
void append_number(std::string& out, double value);
void append_number(std::string& out, float value);

/// Throws core::Error unless `stem` is a plain, non-empty file name without '/' or '\\'.
void check_export_stem(const std::string& stem);

/// Throws core::Error (subject `file`) when `material` has out-of-range values, or names
/// maps while `mesh` has no uvs.
void check_material(const MaterialFiles& material, const SurfaceMesh& mesh,
                    const std::string& file);

/// True when the material references at least one map.
bool references_maps(const MaterialFiles& material);

/// The mesh's live (not deleted) vertices in index order, and each vertex index's position
/// among them (-1 for deleted vertices).
struct VertexOrder {
  std::vector<TriMesh::VertexHandle> vertices;
  std::vector<std::int64_t> output_index;
};
VertexOrder live_vertices(const TriMesh& mesh);

/// The mesh's normal at `vh` as a unit vector; (0, 0, 1) when it is zero or not finite
/// (isolated vertices, degenerate neighbourhoods).
glm::dvec3 unit_vertex_normal(const TriMesh& mesh, TriMesh::VertexHandle vh);

/// Writes `bytes` to the staged temporary for `file_name`; errors name its final path.
void stage_bytes(core::StagedFiles& staged, const std::string& file_name, const std::string& bytes);

/// `path` split into its folder (or ".") and its stem, for the write_* conveniences.
struct PathParts {
  std::filesystem::path folder;
  std::string stem;
};
PathParts split_mesh_path(const std::filesystem::path& path);

}  // namespace texgen::surfaces::detail
