#include "atlas_footprint.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace texgen::surfaces::detail {

namespace {

struct Range {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  void add(double y) {
    low = std::min(low, y);
    high = std::max(high, y);
  }
  bool empty() const { return low > high; }
};

// Range of the second coordinate of triangle t (first coordinate `a`, second `b`) within the
// strip a in [lo, hi].
Range strip_range(const std::array<double, 3>& a, const std::array<double, 3>& b, double lo,
                  double hi) {
  Range range;
  for (std::size_t k = 0; k < 3; ++k) {
    if (a[k] >= lo && a[k] <= hi) range.add(b[k]);
    const std::size_t j = (k + 1) % 3;
    if (a[k] == a[j]) continue;
    for (const double line : {lo, hi}) {
      if ((a[k] - line) * (a[j] - line) <= 0.0) {
        range.add(b[k] + (line - a[k]) / (a[j] - a[k]) * (b[j] - b[k]));
      }
    }
  }
  return range;
}

int floor_int(double x) {
  return static_cast<int>(std::floor(x));
}

// Sets the texels the triangle (columns from a, rows from b) touches.
void scan_triangle(const std::array<double, 3>& a, const std::array<double, 3>& b, int strips,
                   int cells, BitMask& mask) {
  const double a_min = std::min({a[0], a[1], a[2]});
  const double a_max = std::max({a[0], a[1], a[2]});
  const int first = std::max(0, floor_int(a_min - kFootprintMargin));
  const int last = std::min(strips - 1, floor_int(a_max + kFootprintMargin));
  for (int s = first; s <= last; ++s) {
    const Range range = strip_range(a, b, s - kFootprintMargin, s + 1 + kFootprintMargin);
    if (range.empty()) continue;
    const int cell_low = std::max(0, floor_int(range.low - kFootprintMargin));
    const int cell_high = std::min(cells - 1, floor_int(range.high + kFootprintMargin));
    for (int c = cell_low; c <= cell_high; ++c) mask.set(s, c);
  }
}

}  // namespace

Footprint chart_footprint(const ChartLayout& layout, double texels_per_uv) {
  double max_x = 0.0;
  double max_y = 0.0;
  for (const glm::dvec2& t : layout.uv) {
    max_x = std::max(max_x, t.x * texels_per_uv);
    max_y = std::max(max_y, t.y * texels_per_uv);
  }
  Footprint fp;
  fp.width = floor_int(max_x + kFootprintMargin) + 1;
  fp.height = floor_int(max_y + kFootprintMargin) + 1;
  fp.mask = BitMask(fp.width, fp.height);
  for (const auto& corner : layout.corners) {
    std::array<double, 3> x{}, y{};
    for (std::size_t k = 0; k < 3; ++k) {
      x[k] = layout.uv[corner[k]].x * texels_per_uv;
      y[k] = layout.uv[corner[k]].y * texels_per_uv;
    }
    scan_triangle(x, y, fp.width, fp.height, fp.mask);
  }
  return fp;
}

}  // namespace texgen::surfaces::detail
