#pragma once
// Meshes the remesh tests start from: the icosahedron on the unit sphere, its loop-free
// 1-to-4 subdivisions pushed onto the sphere, and a triangulated unit square.

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>

#include <glm/geometric.hpp>

#include "texgen/surfaces/mesh/raw_mesh.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces::testing {

/// The regular icosahedron with its 12 vertices on the unit sphere, counter-clockwise.
inline RawMesh icosahedron() {
  RawMesh raw;
  raw.source = "icosahedron";
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const double p[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                           {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                           {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (const auto& q : p) raw.add_vertex(glm::normalize(glm::dvec3(q[0], q[1], q[2])));
  const std::uint32_t f[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                  {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                  {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                  {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (const auto& t3 : f) raw.add_face({t3[0], t3[1], t3[2]});
  return raw;
}

/// icosahedron() split 1-to-4 `levels` times, every new vertex pushed onto the unit sphere:
/// 10 * 4^levels + 2 vertices.
inline RawMesh subdivided_sphere(int levels) {
  RawMesh mesh = icosahedron();
  for (int level = 0; level < levels; ++level) {
    RawMesh next;
    next.source = "subdivided sphere";
    next.positions = mesh.positions;
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      const std::uint32_t m =
          next.add_vertex(glm::normalize(next.positions[a] + next.positions[b]));
      midpoints.emplace(key, m);
      return m;
    };
    for (std::size_t f = 0; f < mesh.face_count(); ++f) {
      const auto v = mesh.face(f);
      const std::uint32_t a = v[0], b = v[1], c = v[2];
      const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.add_face({a, ab, ca});
      next.add_face({ab, b, bc});
      next.add_face({ca, bc, c});
      next.add_face({ab, bc, ca});
    }
    mesh = std::move(next);
  }
  return mesh;
}

/// The unit square [0,1]^2 at z = 0 as an n x n grid of quads, two triangles each.
inline RawMesh unit_square(std::uint32_t n) {
  RawMesh raw;
  raw.source = "unit square";
  for (std::uint32_t j = 0; j <= n; ++j) {
    for (std::uint32_t i = 0; i <= n; ++i) {
      raw.add_vertex(glm::dvec3(static_cast<double>(i) / n, static_cast<double>(j) / n, 0.0));
    }
  }
  for (std::uint32_t j = 0; j < n; ++j) {
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t v00 = j * (n + 1) + i, v10 = v00 + 1, v01 = v00 + n + 1, v11 = v01 + 1;
      raw.add_face({v00, v10, v11});
      raw.add_face({v00, v11, v01});
    }
  }
  return raw;
}

/// A TriMesh's point as glm.
inline glm::dvec3 position(const TriMesh& mesh, TriMesh::VertexHandle vh) {
  const auto& p = mesh.point(vh);
  return {p[0], p[1], p[2]};
}

}  // namespace texgen::surfaces::testing
