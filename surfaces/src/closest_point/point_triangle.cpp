#include "texgen/surfaces/closest_point/point_triangle.hpp"

#include <glm/geometric.hpp>

namespace texgen::surfaces {

namespace {

/// Closest point of segment [a, b] to p as the weight t of b (a zero-length segment gives a).
double segment_parameter(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  if (!(len2 > 0.0)) return 0.0;
  const double t = glm::dot(p - a, ab) / len2;
  return t <= 0.0 ? 0.0 : (t >= 1.0 ? 1.0 : t);
}

double distance2(const glm::dvec3& x, const glm::dvec3& y) {
  const glm::dvec3 d = x - y;
  return glm::dot(d, d);
}

/// The degenerate case: the best of the three edges (ties to the first).
TrianglePoint closest_on_edges(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                               const glm::dvec3& c) {
  const double t_ab = segment_parameter(p, a, b);
  const double t_bc = segment_parameter(p, b, c);
  const double t_ca = segment_parameter(p, c, a);
  const TrianglePoint candidates[3] = {
      {{1.0 - t_ab, t_ab, 0.0}, a + t_ab * (b - a)},
      {{0.0, 1.0 - t_bc, t_bc}, b + t_bc * (c - b)},
      {{t_ca, 0.0, 1.0 - t_ca}, c + t_ca * (a - c)},
  };
  int best = 0;
  double best_d2 = distance2(p, candidates[0].point);
  for (int i = 1; i < 3; ++i) {
    const double d2 = distance2(p, candidates[i].point);
    if (d2 < best_d2) {
      best = i;
      best_d2 = d2;
    }
  }
  return candidates[best];
}

}  // namespace

TrianglePoint closest_point_on_triangle(const glm::dvec3& p, const glm::dvec3& a,
                                        const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 ab = b - a;
  const glm::dvec3 ac = c - a;
  const glm::dvec3 bc = c - b;
  // Zero-length edges would divide by zero below; such a triangle is a segment or a point.
  if (!(glm::dot(ab, ab) > 0.0) || !(glm::dot(ac, ac) > 0.0) || !(glm::dot(bc, bc) > 0.0)) {
    return closest_on_edges(p, a, b, c);
  }
  // Corner a.
  const glm::dvec3 ap = p - a;
  const double d1 = glm::dot(ab, ap);
  const double d2 = glm::dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {{1.0, 0.0, 0.0}, a};
  // Corner b.
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp);
  const double d4 = glm::dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return {{0.0, 1.0, 0.0}, b};
  // Edge ab (d1 - d3 = |ab|^2 > 0).
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return {{1.0 - v, v, 0.0}, a + v * ab};
  }
  // Corner c.
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp);
  const double d6 = glm::dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return {{0.0, 0.0, 1.0}, c};
  // Edge ac (d2 - d6 = |ac|^2 > 0).
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return {{1.0 - w, 0.0, w}, a + w * ac};
  }
  // Edge bc ((d4 - d3) + (d5 - d6) = |bc|^2 > 0).
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {{0.0, 1.0 - w, w}, b + w * bc};
  }
  // Inside: va + vb + vc is |ab x ac|^2, zero (or lost to rounding) for collinear corners.
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) return closest_on_edges(p, a, b, c);
  const double denom = 1.0 / sum;
  double v = vb * denom;
  double w = vc * denom;
  v = v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v);
  w = w < 0.0 ? 0.0 : (w > 1.0 - v ? 1.0 - v : w);
  return {{1.0 - v - w, v, w}, a + ab * v + ac * w};
}

}  // namespace texgen::surfaces
