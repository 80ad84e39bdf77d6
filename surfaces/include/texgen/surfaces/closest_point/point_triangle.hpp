#pragma once
/// \file
/// The exact closest point of one triangle to a point, in double precision (Ericson,
/// Real-Time Collision Detection, section 5.1.5), with degenerate triangles handled.

#include <array>

#include <glm/vec3.hpp>

namespace texgen::surfaces {

/// A point of a triangle and its barycentric coordinates.
struct TrianglePoint {
  /// Weights of the corners a, b, c: each in [0, 1], summing to 1 (up to rounding in the last
  /// place for points strictly inside).
  std::array<double, 3> barycentric{1.0, 0.0, 0.0};
  glm::dvec3 point{0.0};  ///< the point itself, a + v (b - a) + w (c - a); object units
};

/// The point of triangle (a, b, c) closest to `p` (Voronoi regions of corners, edges, inside).
/// A point on a corner or an edge gets that corner or edge exactly (zero weights elsewhere).
/// Degenerate triangles (a zero-length edge or collinear corners) are treated as the union of
/// their three edges, so the result is always finite for finite input.
TrianglePoint closest_point_on_triangle(const glm::dvec3& p, const glm::dvec3& a,
                                        const glm::dvec3& b, const glm::dvec3& c);

}  // namespace texgen::surfaces
