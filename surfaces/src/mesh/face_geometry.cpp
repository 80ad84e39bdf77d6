#include "mesh/face_geometry.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "texgen/surfaces/mesh/info.hpp"

namespace texgen::surfaces::detail {

glm::dvec3 twice_area_vector(std::span<const glm::dvec3> corners) {
  const std::size_t n = corners.size();
  if (n < 3) return glm::dvec3(0.0);
  if (n == 3) return glm::cross(corners[1] - corners[0], corners[2] - corners[0]);
  glm::dvec3 sum(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    // Relative to corner 0 so that far-from-origin polygons keep their precision.
    sum += glm::cross(corners[i] - corners[0], corners[(i + 1) % n] - corners[0]);
  }
  return sum;
}

bool has_zero_area(std::span<const glm::dvec3> corners) {
  const std::size_t n = corners.size();
  double longest2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 d = corners[(i + 1) % n] - corners[i];
    longest2 = std::max(longest2, glm::dot(d, d));
  }
  const double area2 = glm::length(twice_area_vector(corners));
  if (!std::isfinite(area2) || !std::isfinite(longest2)) return false;
  return area2 <= kDegenerateAreaRatio * longest2;
}

}  // namespace texgen::surfaces::detail
