#include "atlas/orient.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/common.hpp>

namespace texgen::surfaces::detail {

namespace {

double cross(const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Andrew's monotone chain; counter-clockwise, no collinear points.
std::vector<glm::dvec2> convex_hull(std::vector<glm::dvec2> points) {
  std::sort(points.begin(), points.end(), [](const glm::dvec2& a, const glm::dvec2& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<glm::dvec2> hull(2 * points.size());
  std::size_t k = 0;
  for (const glm::dvec2& p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  const std::size_t lower = k + 1;
  for (std::size_t i = points.size() - 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

struct MinimalBox {
  double area = 0.0;
  glm::dvec2 axis{1.0, 0.0};  ///< direction of the box's first side
};

// The least-area bounding box over the convex hull's edge directions (axis (1, 0) and the
// axis-aligned box when the hull has no area).
MinimalBox minimal_box(const std::vector<glm::dvec2>& uv) {
  const std::vector<glm::dvec2> hull = convex_hull(uv);
  MinimalBox best{std::numeric_limits<double>::infinity(), glm::dvec2(1.0, 0.0)};
  for (std::size_t i = 0; i < hull.size() && hull.size() >= 3; ++i) {
    const glm::dvec2 edge = hull[(i + 1) % hull.size()] - hull[i];
    const double length = std::sqrt(edge.x * edge.x + edge.y * edge.y);
    if (!(length > 0.0)) continue;
    const glm::dvec2 axis = edge / length;
    double min_a = std::numeric_limits<double>::infinity(), max_a = -min_a;
    double min_b = min_a, max_b = -min_a;
    for (const glm::dvec2& p : hull) {
      const double a = p.x * axis.x + p.y * axis.y;
      const double b = -p.x * axis.y + p.y * axis.x;
      min_a = std::min(min_a, a);
      max_a = std::max(max_a, a);
      min_b = std::min(min_b, b);
      max_b = std::max(max_b, b);
    }
    const double area = (max_a - min_a) * (max_b - min_b);
    if (area < best.area) best = {area, axis};
  }
  if (!std::isfinite(best.area)) best.area = 0.0;
  return best;
}

}  // namespace

double minimal_box_area(const std::vector<glm::dvec2>& uv) {
  return minimal_box(uv).area;
}

void orient_to_minimal_box(ChartLayout& layout) {
  const glm::dvec2 best_axis = minimal_box(layout.uv).axis;
  // Rotate so that best_axis becomes +u (a rotation: determinant +1).
  glm::dvec2 low(std::numeric_limits<double>::infinity());
  for (glm::dvec2& t : layout.uv) {
    t = glm::dvec2(t.x * best_axis.x + t.y * best_axis.y, -t.x * best_axis.y + t.y * best_axis.x);
    low = glm::min(low, t);
  }
  for (glm::dvec2& t : layout.uv) t -= low;
}

std::vector<glm::dvec2> rotated_to_origin(const std::vector<glm::dvec2>& uv, double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  std::vector<glm::dvec2> out;
  out.reserve(uv.size());
  glm::dvec2 low(std::numeric_limits<double>::infinity());
  for (const glm::dvec2& t : uv) {
    out.emplace_back(c * t.x - s * t.y, s * t.x + c * t.y);
    low = glm::min(low, out.back());
  }
  for (glm::dvec2& t : out) t -= low;
  return out;
}

}  // namespace texgen::surfaces::detail
