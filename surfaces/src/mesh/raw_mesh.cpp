#include "texgen/surfaces/mesh/raw_mesh.hpp"

#include <cassert>
#include <limits>
#include <stdexcept>

namespace texgen::surfaces {

std::uint32_t RawMesh::add_vertex(const glm::dvec3& p) {
  if (positions.size() >= std::numeric_limits<std::uint32_t>::max()) {
    throw std::length_error("RawMesh: more than 2^32 - 1 vertices");
  }
  positions.push_back(p);
  return static_cast<std::uint32_t>(positions.size() - 1);
}

void RawMesh::add_face(std::span<const std::uint32_t> vertices, std::span<const glm::dvec2> uvs) {
  assert(uvs.empty() || uvs.size() == vertices.size());
  if (corner_vertices.size() + vertices.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw std::length_error("RawMesh: more than 2^32 - 1 face corners");
  }
  const bool stores_uvs = !corner_uvs.empty() || !uvs.empty();
  if (corner_uvs.empty() && !uvs.empty()) {
    corner_uvs.assign(corner_vertices.size(), glm::dvec2(0.0));  // earlier faces: (0, 0)
  }
  corner_vertices.insert(corner_vertices.end(), vertices.begin(), vertices.end());
  if (stores_uvs) {
    if (uvs.empty()) {
      corner_uvs.insert(corner_uvs.end(), vertices.size(), glm::dvec2(0.0));
    } else {
      corner_uvs.insert(corner_uvs.end(), uvs.begin(), uvs.end());
    }
  }
  face_starts.push_back(static_cast<std::uint32_t>(corner_vertices.size()));
}

}  // namespace texgen::surfaces
