#pragma once
// Geometric tests on one face shared by inspection and repair.

#include <span>

#include <glm/vec3.hpp>

namespace texgen::surfaces::detail {

/// Twice the area vector of a polygon (Newell's method; exact cross product for triangles).
glm::dvec3 twice_area_vector(std::span<const glm::dvec3> corners);

/// True when twice the polygon's area is at most kDegenerateAreaRatio times its longest edge
/// squared (corners collinear or coincident). False for non-finite corners.
bool has_zero_area(std::span<const glm::dvec3> corners);

}  // namespace texgen::surfaces::detail
