#include "atlas/footprint.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace texgen::surfaces::detail {

namespace {

// floor() as an int for |x| < 2^31 (std::floor is a library call without SSE4.1).
int floor_int(double x) {
  const int truncated = static_cast<int>(x);
  return static_cast<double>(truncated) > x ? truncated - 1 : truncated;
}

// Sets the texels the triangle (columns from a, rows from b) touches, in the transposed mask
// (one row per column strip, so that each strip is one span of bits). In the strip of columns
// [lo, hi] the triangle's rows range over its corners inside the strip and the points where
// its edges cross the strip's sides.
void scan_triangle(const std::array<double, 3>& a, const std::array<double, 3>& b, int strips,
                   int cells, BitMask& columns) {
  struct Edge {
    double a0, a1, b0, da, db;  // from corner k to corner k + 1
    bool crosses_columns;       // false when the edge is vertical (along a strip)
  };
  std::array<Edge, 3> edges{};
  for (std::size_t k = 0; k < 3; ++k) {
    const std::size_t j = k == 2 ? 0 : k + 1;
    edges[k] = {a[k], a[j], b[k], a[j] - a[k], b[j] - b[k], a[k] != a[j]};
  }
  const double a_min = std::min({a[0], a[1], a[2]});
  const double a_max = std::max({a[0], a[1], a[2]});
  const int first = std::max(0, floor_int(a_min - kFootprintMargin));
  const int last = std::min(strips - 1, floor_int(a_max + kFootprintMargin));
  for (int s = first; s <= last; ++s) {
    const double lo = s - kFootprintMargin;
    const double hi = s + 1 + kFootprintMargin;
    double low = std::numeric_limits<double>::infinity();
    double high = -low;
    auto add = [&](double y) {
      low = std::min(low, y);
      high = std::max(high, y);
    };
    for (std::size_t k = 0; k < 3; ++k) {
      if (a[k] >= lo && a[k] <= hi) add(b[k]);
    }
    for (const Edge& e : edges) {
      if (!e.crosses_columns) continue;
      if ((e.a0 - lo) * (e.a1 - lo) <= 0.0) add(e.b0 + (lo - e.a0) / e.da * e.db);
      if ((e.a0 - hi) * (e.a1 - hi) <= 0.0) add(e.b0 + (hi - e.a0) / e.da * e.db);
    }
    if (low > high) continue;
    const int cell_low = std::max(0, floor_int(low - kFootprintMargin));
    const int cell_high = std::min(cells - 1, floor_int(high + kFootprintMargin));
    columns.set_span(s, cell_low, std::max(cell_low, cell_high + 1));
  }
}

}  // namespace

FootprintSize footprint_size(const std::vector<glm::dvec2>& uv, double texels_per_uv) {
  double max_x = 0.0;
  double max_y = 0.0;
  for (const glm::dvec2& t : uv) {
    max_x = std::max(max_x, t.x * texels_per_uv);
    max_y = std::max(max_y, t.y * texels_per_uv);
  }
  return {floor_int(max_x + kFootprintMargin) + 1, floor_int(max_y + kFootprintMargin) + 1};
}

std::vector<std::array<std::uint32_t, 2>> chart_outline(
    const std::vector<std::array<std::uint32_t, 3>>& corners) {
  std::vector<std::array<std::uint32_t, 2>> edges;
  edges.reserve(3 * corners.size());
  for (const auto& c : corners) {
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t u = c[k], v = c[k == 2 ? 0 : k + 1];
      edges.push_back({std::min(u, v), std::max(u, v)});
    }
  }
  std::sort(edges.begin(), edges.end());
  std::vector<std::array<std::uint32_t, 2>> outline;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if ((j - i) % 2 == 1) outline.push_back(edges[i]);  // an inner edge has two triangles
    i = j;
  }
  return outline;
}

Footprint chart_footprint(const std::vector<std::array<std::uint32_t, 2>>& outline,
                          const std::vector<glm::dvec2>& uv, double texels_per_uv) {
  const FootprintSize size = footprint_size(uv, texels_per_uv);
  Footprint fp;
  fp.width = size.width;
  fp.height = size.height;
  fp.columns = BitMask(fp.height, fp.width);
  // Inside: the texels whose centre the outline encloses (crossings of each strip's centre
  // line, paired up; half-open at the edges' ends, so a vertex on the line counts once).
  std::vector<std::pair<int, double>> crossings;  // (strip, row coordinate)
  for (const auto& e : outline) {
    glm::dvec2 p = uv[e[0]] * texels_per_uv, q = uv[e[1]] * texels_per_uv;
    if (p.x > q.x) std::swap(p, q);
    const int first = std::max(0, static_cast<int>(std::ceil(p.x - 0.5)));
    const int end = std::min(fp.width, static_cast<int>(std::ceil(q.x - 0.5)));
    const double slope = q.x > p.x ? (q.y - p.y) / (q.x - p.x) : 0.0;
    for (int s = first; s < end; ++s) crossings.emplace_back(s, p.y + (s + 0.5 - p.x) * slope);
  }
  std::sort(crossings.begin(), crossings.end());
  std::size_t i = 0;
  while (i + 1 < crossings.size()) {
    const int s = crossings[i].first;
    if (crossings[i + 1].first != s) {  // a closed outline crosses a line an even number of times
      ++i;
      continue;
    }
    const int low = std::max(0, static_cast<int>(std::ceil(crossings[i].second - 0.5)));
    const int high =
        std::min(fp.height, static_cast<int>(std::floor(crossings[i + 1].second - 0.5)) + 1);
    if (low < high) fp.columns.set_span(s, low, high);
    i += 2;
  }
  // The outline itself, conservatively (an edge as a triangle with two equal corners).
  for (const auto& e : outline) {
    const glm::dvec2 p = uv[e[0]] * texels_per_uv, q = uv[e[1]] * texels_per_uv;
    scan_triangle({p.x, q.x, q.x}, {p.y, q.y, q.y}, fp.width, fp.height, fp.columns);
  }
  fp.mask = fp.columns.transposed();
  return fp;
}

}  // namespace texgen::surfaces::detail
