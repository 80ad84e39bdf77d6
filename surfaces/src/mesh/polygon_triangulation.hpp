#pragma once
// Triangulation of one planar-ish polygon by ear clipping in its best-fit plane.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace texgen::surfaces::detail {

/// Triangles (indices into `corners`, counter-clockwise like the polygon) covering the
/// polygon: always corners.size() - 2 of them. Convex polygons give the fan from corner 0;
/// concave ones are ear-clipped in the plane of the Newell normal; polygons with no usable
/// plane (collinear, NaN) fall back to the fan.
std::vector<std::array<std::uint32_t, 3>> triangulate_polygon(std::span<const glm::dvec3> corners);

}  // namespace texgen::surfaces::detail
