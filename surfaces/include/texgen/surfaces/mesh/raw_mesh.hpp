#pragma once
/// \file
/// An indexed polygon soup exactly as a file or generator gave it: it may be non-manifold,
/// degenerate or hold non-finite coordinates, which an OpenMesh mesh cannot represent.
/// Inspection works on it; build_surface_mesh() turns it into a TriMesh.

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace texgen::surfaces {

/// Vertex positions (object units) plus polygons as lists of vertex indices, with optional
/// per-corner texture coordinates (OBJ convention: origin bottom-left, v up).
struct RawMesh {
  std::vector<glm::dvec3> positions;
  /// Face f owns corners [face_starts[f], face_starts[f + 1]); always starts with 0.
  std::vector<std::uint32_t> face_starts{0};
  /// Vertex index of every corner, faces back to back.
  std::vector<std::uint32_t> corner_vertices;
  /// Empty (no UVs) or exactly one uv per corner. Seams are corners of one vertex whose uvs
  /// differ.
  std::vector<glm::dvec2> corner_uvs;
  /// Where it came from (file path or generator name), for messages.
  std::string source;
  /// Lower-case format name: "obj", "off", "ply", "stl", "gltf", "glb" or "generated".
  std::string format = "generated";

  std::size_t face_count() const { return face_starts.size() - 1; }
  std::size_t corner_count() const { return corner_vertices.size(); }
  bool has_uvs() const { return !corner_uvs.empty(); }

  /// The vertex indices of face `f` (0 <= f < face_count()).
  std::span<const std::uint32_t> face(std::size_t f) const {
    return {corner_vertices.data() + face_starts[f], face_starts[f + 1] - face_starts[f]};
  }
  /// The corner uvs of face `f`; empty when the mesh has no UVs.
  std::span<const glm::dvec2> face_uvs(std::size_t f) const {
    if (corner_uvs.empty()) return {};
    return {corner_uvs.data() + face_starts[f], face_starts[f + 1] - face_starts[f]};
  }

  /// Appends a vertex and returns its index.
  std::uint32_t add_vertex(const glm::dvec3& p);
  /// Appends a polygon. `uvs` must be empty, or as long as `vertices` when the mesh stores
  /// UVs; the first face with UVs decides that the mesh has them (earlier faces get (0, 0)).
  void add_face(std::span<const std::uint32_t> vertices, std::span<const glm::dvec2> uvs = {});
  void add_face(std::initializer_list<std::uint32_t> vertices) {
    add_face(std::span<const std::uint32_t>(vertices.begin(), vertices.size()));
  }
};

}  // namespace texgen::surfaces
