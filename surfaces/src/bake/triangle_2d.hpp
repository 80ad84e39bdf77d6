#pragma once
// Texel-space triangle geometry for the atlas baker: inside tests, the Chebyshev-distance
// test of edge dilation, and the barycentrics of a point or of its nearest triangle point.
// Inline: the rasteriser calls these per texel.

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace texgen::surfaces::detail {

/// A texel-space triangle with its edge functions oriented so the inside is positive,
/// whichever way its corners wind (mirrored charts wind clockwise).
class Triangle2d {
 public:
  Triangle2d() = default;
  explicit Triangle2d(const glm::dvec2 corners[3]) : c_{corners[0], corners[1], corners[2]} {
    const double area2 = cross(c_[1] - c_[0], c_[2] - c_[0]);
    sign_ = area2 < 0.0 ? -1.0 : 1.0;
    inv_area2_ = 1.0 / area2;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec2 e = edge(k);
      edge_length_[k] = glm::length(e);
      edge_l1_[k] = std::abs(e.x) + std::abs(e.y);
    }
  }

  /// Edge opposite corner k: from corner k+1 to corner k+2.
  glm::dvec2 edge(int k) const { return c_[(k + 2) % 3] - c_[(k + 1) % 3]; }

  /// Edge function of the edge opposite corner k at q: positive inside, times |edge| the
  /// distance to the edge's line.
  double edge_function(int k, const glm::dvec2& q) const {
    return sign_ * cross(edge(k), q - c_[(k + 1) % 3]);
  }

  /// True when q lies inside or on the triangle. Points within 1e-9 texels outside an edge
  /// count as inside, so rounding cannot open cracks between triangles sharing an edge.
  bool contains(const glm::dvec2& q) const {
    for (int k = 0; k < 3; ++k) {
      if (!(edge_function(k, q) >= -kInsideTolerance * edge_length_[k])) return false;
    }
    return true;
  }

  /// True when the square [q - d, q + d]^2 meets the half-planes of all three edges. With q
  /// within d of the triangle's bounding box along both axes (the caller's loop bounds),
  /// this is exactly "Chebyshev distance from q to the triangle <= d" (separating axes).
  bool within_chebyshev(const glm::dvec2& q, double d) const {
    for (int k = 0; k < 3; ++k) {
      if (!(edge_function(k, q) + d * edge_l1_[k] >= 0.0)) return false;
    }
    return true;
  }

  /// Barycentric coordinates of q (may be slightly negative on the edges).
  glm::dvec3 barycentric(const glm::dvec2& q) const {
    const double s = sign_ * inv_area2_;
    return {edge_function(0, q) * s, edge_function(1, q) * s, edge_function(2, q) * s};
  }

  /// Barycentric coordinates (all >= 0, summing to 1) of the triangle point nearest to q
  /// (Euclidean; Ericson, Real-Time Collision Detection 5.1.5).
  glm::dvec3 nearest_barycentric(const glm::dvec2& q) const {
    const glm::dvec2 ab = c_[1] - c_[0], ac = c_[2] - c_[0], ap = q - c_[0];
    const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0 && d2 <= 0.0) return {1.0, 0.0, 0.0};
    const glm::dvec2 bp = q - c_[1];
    const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0 && d4 <= d3) return {0.0, 1.0, 0.0};
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
      const double v = d1 / (d1 - d3);
      return {1.0 - v, v, 0.0};
    }
    const glm::dvec2 cp = q - c_[2];
    const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0 && d5 <= d6) return {0.0, 0.0, 1.0};
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
      const double w = d2 / (d2 - d6);
      return {1.0 - w, 0.0, w};
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
      const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
      return {0.0, 1.0 - w, w};
    }
    // Inside (only reached by points the caller did not find inside: rounding).
    const double denom = 1.0 / (va + vb + vc);
    const double v = vb * denom, w = vc * denom;
    return {1.0 - v - w, v, w};
  }

  /// The point with barycentric coordinates b.
  glm::dvec2 point(const glm::dvec3& b) const { return b.x * c_[0] + b.y * c_[1] + b.z * c_[2]; }

 private:
  static constexpr double kInsideTolerance = 1e-9;  // texels
  static double cross(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

  glm::dvec2 c_[3];
  double sign_ = 1.0;
  double inv_area2_ = 0.0;
  double edge_length_[3] = {};
  double edge_l1_[3] = {};
};

}  // namespace texgen::surfaces::detail
