#pragma once
// The atlas figures of uv_atlas.hpp accumulated triangle by triangle: L2 stretch with the
// global scale removed, uv area, and flipped triangles.

#include <cstddef>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "atlas/faces.hpp"
#include "atlas/layout.hpp"

namespace texgen::surfaces::detail {

class StretchSum {
 public:
  /// Adds the triangle with 3D corners p and uvs uv (any uv scale).
  void add(const glm::dvec3 p[3], const glm::dvec2 uv[3]);
  void add(const StretchSum& other);

  double area_3d() const { return area_3d_; }
  double area_uv() const { return area_uv_; }  ///< sum of |uv areas|
  /// sqrt(sum(A_i L2_i^2) / sum(A_i)) with uvs scaled so that uv area == 3D area; 1 for no
  /// area at all; infinite when a triangle with 3D area has no uv area.
  double l2_stretch() const;

 private:
  double area_3d_ = 0.0;
  double area_uv_ = 0.0;
  double weighted_l2_squared_ = 0.0;  // sum A_i L2_i^2 at the uvs as given
};

/// Figures of one flattened chart.
struct ChartQuality {
  StretchSum stretch;
  std::size_t flipped = 0;  ///< twice uv area <= 0 (the chart is oriented positively first)
  bool finite = true;       ///< every uv finite
};

ChartQuality measure_chart(const AtlasFaces& table, const ChartLayout& layout);

/// Mirrors the chart (u -> -u) if its total uv area is negative, then scales its uvs so that
/// its uv area equals its 3D area. Uvs are then in object units.
void normalize_chart(const AtlasFaces& table, ChartLayout& layout);

}  // namespace texgen::surfaces::detail
