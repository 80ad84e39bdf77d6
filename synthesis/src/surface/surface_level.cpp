#include "surface/surface_level.hpp"

#include <glm/geometric.hpp>

#include "texgen/surfaces/remesh/remesh.hpp"

namespace texgen::synthesis::surface {

glm::dvec2 SurfaceLevel::exemplar_offset(int v, const glm::dvec3& d, double texel_size) const {
  const auto i = static_cast<std::size_t>(v);
  // Rows run down the exemplar while up runs up the surface.
  return glm::dvec2(glm::dot(d, right[i]), -glm::dot(d, up[i])) / texel_size;
}

SurfaceLevel build_surface_level(const surfaces::TriMesh& source, double edge,
                                 const surfaces::DirectionFieldOptions& direction) {
  SurfaceLevel level;
  surfaces::RemeshOptions remesh;
  remesh.decimate_below = 0.75;
  level.mesh = surfaces::remesh_to_edge_length(source, edge, remesh).mesh;
  level.field = surfaces::build_direction_field(level.mesh, direction);
  const std::size_t n = level.mesh.n_vertices();
  level.position.resize(n);
  level.normal.resize(n);
  level.right.resize(n);
  level.up.resize(n);
  level.ring_start.assign(n + 1, 0);
  for (const surfaces::TriMesh::VertexHandle v : level.mesh.vertices()) {
    const auto i = static_cast<std::size_t>(v.idx());
    const surfaces::TriMesh::Point& p = level.mesh.point(v);
    const surfaces::TriMesh::Normal& m = level.mesh.normal(v);
    level.position[i] = {p[0], p[1], p[2]};
    glm::dvec3 nrm{m[0], m[1], m[2]};
    nrm = glm::length(nrm) > 0.0 ? glm::normalize(nrm) : glm::dvec3(0.0, 0.0, 1.0);
    level.normal[i] = nrm;
    glm::dvec3 up = level.field.direction[i];
    if (!(glm::length(up) > 0.5)) up = glm::dvec3(0.0);  // isolated vertex: any frame
    level.up[i] = up;
    level.right[i] = glm::cross(up, nrm);
    for (const surfaces::TriMesh::VertexHandle nb : level.mesh.vv_range(v)) {
      level.ring.push_back(nb.idx());
    }
    level.ring_start[i + 1] = static_cast<int>(level.ring.size());
  }
  level.field.direction.clear();
  return level;
}

}  // namespace texgen::synthesis::surface
