#pragma once
// One level of the surface hierarchy: the surface remeshed to the level's edge, a frame per
// vertex (the exemplar's right and up, up along the direction field) and the one-rings.

#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "texgen/surfaces/direction_field/direction_field.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::synthesis::surface {

struct SurfaceLevel {
  surfaces::TriMesh mesh;
  std::vector<glm::dvec3> position, normal, right, up;  ///< per vertex index
  std::vector<int> ring_start, ring;                    ///< one-rings, CSR by vertex index
  surfaces::DirectionField field;

  int vertex_count() const { return static_cast<int>(position.size()); }
  /// Exemplar texels (column, row) of tangent displacement `d` (object units) in vertex
  /// `v`'s frame.
  glm::dvec2 exemplar_offset(int v, const glm::dvec3& d, double texel_size) const;
};

/// `source` remeshed to `edge` (object units), its direction field and frames.
SurfaceLevel build_surface_level(const surfaces::TriMesh& source, double edge,
                                 const surfaces::DirectionFieldOptions& direction);

}  // namespace texgen::synthesis::surface
