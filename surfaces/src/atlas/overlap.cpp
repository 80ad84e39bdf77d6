#include "atlas/overlap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include <glm/common.hpp>

namespace texgen::surfaces::detail {

namespace {

struct Segment {
  std::uint32_t a, b;  ///< local vertices
};

/// Edges of the layout used by exactly one of its faces.
std::vector<Segment> boundary_segments(const ChartLayout& layout) {
  std::unordered_map<std::uint64_t, int> uses;
  uses.reserve(layout.corners.size() * 3);
  const auto key = [](std::uint32_t a, std::uint32_t b) {
    return (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
  };
  for (const auto& c : layout.corners) {
    for (int k = 0; k < 3; ++k) ++uses[key(c[k], c[(k + 1) % 3])];
  }
  std::vector<Segment> out;
  for (const auto& [k, n] : uses) {
    if (n == 1) out.push_back({static_cast<std::uint32_t>(k >> 32), static_cast<std::uint32_t>(k)});
  }
  // unordered_map order is not deterministic across libraries: sort for a stable result.
  std::sort(out.begin(), out.end(),
            [](const Segment& x, const Segment& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  return out;
}

double orient(const glm::dvec2& p, const glm::dvec2& q, const glm::dvec2& r) {
  return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
}

bool on_segment(const glm::dvec2& p, const glm::dvec2& q, const glm::dvec2& r) {
  return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
         r.y <= std::max(p.y, q.y);
}

/// Closed segments pq and rs share a point.
bool segments_meet(const glm::dvec2& p, const glm::dvec2& q, const glm::dvec2& r,
                   const glm::dvec2& s) {
  const double d1 = orient(r, s, p), d2 = orient(r, s, q);
  const double d3 = orient(p, q, r), d4 = orient(p, q, s);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  return (d1 == 0 && on_segment(r, s, p)) || (d2 == 0 && on_segment(r, s, q)) ||
         (d3 == 0 && on_segment(p, q, r)) || (d4 == 0 && on_segment(p, q, s));
}

}  // namespace

bool chart_boundary_crosses_itself(const ChartLayout& layout) {
  const std::vector<Segment> segments = boundary_segments(layout);
  if (segments.size() < 4) return false;
  glm::dvec2 lo(INFINITY), hi(-INFINITY);
  double length = 0.0;
  for (const Segment& s : segments) {
    for (const std::uint32_t v : {s.a, s.b}) {
      lo = glm::min(lo, layout.uv[v]);
      hi = glm::max(hi, layout.uv[v]);
    }
    const glm::dvec2 d = layout.uv[s.b] - layout.uv[s.a];
    length += std::sqrt(d.x * d.x + d.y * d.y);
  }
  // A grid of cells about one mean segment long: each segment lands in a few cells.
  const double cell = std::max(length / static_cast<double>(segments.size()), 1e-300);
  const auto cells_x = static_cast<std::size_t>(std::clamp((hi.x - lo.x) / cell, 1.0, 4096.0));
  const auto cells_y = static_cast<std::size_t>(std::clamp((hi.y - lo.y) / cell, 1.0, 4096.0));
  const double sx = static_cast<double>(cells_x) / std::max(hi.x - lo.x, 1e-300);
  const double sy = static_cast<double>(cells_y) / std::max(hi.y - lo.y, 1e-300);
  const auto column = [&](double x) {
    return std::min(static_cast<std::size_t>(std::max((x - lo.x) * sx, 0.0)), cells_x - 1);
  };
  const auto row = [&](double y) {
    return std::min(static_cast<std::size_t>(std::max((y - lo.y) * sy, 0.0)), cells_y - 1);
  };
  std::vector<std::vector<std::uint32_t>> grid(cells_x * cells_y);
  for (std::uint32_t i = 0; i < segments.size(); ++i) {
    const glm::dvec2 p = layout.uv[segments[i].a], q = layout.uv[segments[i].b];
    for (std::size_t y = row(std::min(p.y, q.y)); y <= row(std::max(p.y, q.y)); ++y) {
      for (std::size_t x = column(std::min(p.x, q.x)); x <= column(std::max(p.x, q.x)); ++x) {
        std::vector<std::uint32_t>& bucket = grid[y * cells_x + x];
        for (const std::uint32_t j : bucket) {
          const Segment& s = segments[i];
          const Segment& t = segments[j];
          if (s.a == t.a || s.a == t.b || s.b == t.a || s.b == t.b) continue;
          if (segments_meet(p, q, layout.uv[t.a], layout.uv[t.b])) return true;
        }
        bucket.push_back(i);
      }
    }
  }
  return false;
}

}  // namespace texgen::surfaces::detail
