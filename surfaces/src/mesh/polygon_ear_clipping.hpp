#pragma once
// Ear clipping of one simple polygon in the plane: an ear is tested only against the corners
// that can block it (reflex ones, spikes, repeated points), found through a z-order index of
// them over the polygon's bounding box (the approach of mapbox/earcut). Near-linear for combs
// and ordinary polygons; long thin ears over many reflex corners, or many walks round a
// spiral, are still superlinear (figures in docs/reliability.md).

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

namespace texgen::surfaces::detail {

/// Twice the signed area of the triangle abc: > 0 when it turns counter-clockwise.
inline double cross2(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

/// Triangles (indices into `corners`, counter-clockwise) covering the counter-clockwise
/// polygon `corners` (at least 3): always corners.size() - 2 of them. The walk starts at
/// corner 1 and, after each ear, goes on at the corner after it, so runs of convex corners
/// become fans. A rest without an ear (a self-intersecting or degenerate polygon) is fanned
/// so that every corner is still covered.
std::vector<std::array<std::uint32_t, 3>> clip_ears(std::span<const glm::dvec2> corners);

}  // namespace texgen::surfaces::detail
