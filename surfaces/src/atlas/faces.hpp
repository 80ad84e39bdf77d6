#pragma once
// The face table every atlas stage works on: corners, neighbours, normals and areas of the
// mesh's triangles, indexed by OpenMesh face index.

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces::detail {

inline constexpr std::int32_t kNoFace = -1;

/// Twice-area / longest-edge^2 below which a triangle is too thin to flatten: it gets a
/// made-up chart of its own (its 3D area, and so its weight in the figures, is ~0).
inline constexpr double kAtlasSliverRatio = 1e-10;

struct AtlasFace {
  /// Corner k is the to-vertex of halfedge[k] (OpenMesh's fh_range order); edge k runs from
  /// corner k - 1 to corner k.
  std::array<std::uint32_t, 3> vertex{};
  std::array<std::uint32_t, 3> halfedge{};
  std::array<std::int32_t, 3> neighbour{kNoFace, kNoFace, kNoFace};  ///< across edge k
  std::array<double, 3> edge_length{};
  glm::dvec3 normal{0.0};    ///< unit; zero for degenerate faces
  glm::dvec3 centroid{0.0};  ///< object units
  double area = 0.0;         ///< object units^2
  bool present = false;      ///< false for deleted faces
  bool degenerate = false;   ///< below kAtlasSliverRatio: gets a made-up chart
};

struct AtlasFaces {
  std::vector<AtlasFace> faces;       ///< one per OpenMesh face index
  std::vector<glm::dvec3> positions;  ///< one per OpenMesh vertex index
  std::size_t present_faces = 0;
  double mean_edge_length = 0.0;  ///< over present faces
};

AtlasFaces collect_atlas_faces(const TriMesh& mesh);

/// Position of corner k of face f.
inline const glm::dvec3& corner_position(const AtlasFaces& t, std::uint32_t f, int k) {
  return t.positions[t.faces[f].vertex[static_cast<std::size_t>(k)]];
}

}  // namespace texgen::surfaces::detail
