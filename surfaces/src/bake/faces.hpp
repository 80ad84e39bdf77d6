#pragma once
// Per-triangle data the atlas baker needs, gathered once from the mesh: corners in object
// space and in texel space, vertex normals, tangents and the texel footprint.

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "bake/triangle_2d.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"
#include "texgen/surfaces/mesh/tangent_frame.hpp"

namespace texgen::surfaces::detail {

/// One triangle ready for baking. Corner k is the to-vertex of the face's k-th halfedge
/// (the order face_tangents() uses).
struct BakeFace {
  glm::dvec3 position[3];
  glm::dvec3 vertex_normal[3];            ///< as stored in the mesh (not necessarily unit)
  glm::dvec3 face_normal{0.0, 0.0, 1.0};  ///< unit, (0,0,1) when the triangle has no area
  glm::dvec2 uv[3];
  /// Corners in texel space: x = u * size - 0.5, y = (1 - v) * size - 0.5, so texel (i, j)
  /// is centred at (i, j).
  glm::dvec2 texel[3];
  Triangle2d triangle;  ///< of `texel`; meaningful only when rasterisable
  FaceTangents tangents;
  float footprint = 0.0f;  ///< object units per texel, 0 for zero 3D area
  /// False for non-finite corners or (almost) zero uv area: the face covers no texel.
  bool rasterisable = false;
};

/// Every face of `mesh` (deleted ones too, with rasterisable = false, so indices stay the
/// face indices) for a map of `size` texels.
std::vector<BakeFace> collect_bake_faces(const TriMesh& mesh, int size);

}  // namespace texgen::surfaces::detail
