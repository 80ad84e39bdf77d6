#include "atlas/packing.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include <tbb/parallel_for.h>
#include <glm/common.hpp>

#include "atlas/footprint.hpp"
#include "atlas/orient.hpp"
#include "atlas/placement.hpp"
#include "texgen/core/error.hpp"

namespace texgen::surfaces::detail {

namespace {

// Relative precision of the density search (bisection stops when hi / lo is below).
constexpr double kDensityPrecision = 1.01;
constexpr int kMaxAttempts = 64;
// Densities tried above the bisection's result: limit * (1 + kProbeStep * k), k = 1..kProbesAbove.
constexpr int kProbesAbove = 4;
constexpr double kProbeStep = 0.012;

double uv_area(const ChartLayout& chart) {
  double twice = 0.0;
  for (std::size_t i = 0; i < chart.faces.size(); ++i) twice += twice_uv_area(chart, i);
  return 0.5 * std::abs(twice);
}

struct Attempt {
  bool fits = false;
  std::vector<FootprintSize> sizes;
  std::vector<Placement> placements;
};

// The turned footprints of the charts in placement order, rasterised on demand in batches
// (in parallel; each is a pure function of its chart, so the thread count changes nothing).
class LazyTurns {
 public:
  LazyTurns(const std::vector<ChartLayout>& charts, const std::vector<std::size_t>& order,
            double density, int padding)
      : charts_(charts),
        order_(order),
        density_(density),
        padding_(padding),
        turns_(order.size()) {}

  const ChartTurns& operator()(std::size_t rank) {
    if (rank >= made_) {
      const std::size_t end = std::min(order_.size(), std::max(rank + 1, made_ + batch_));
      tbb::parallel_for(made_, end, [&](std::size_t r) {
        turns_[r] = make_chart_turns(chart_footprint(charts_[order_[r]], density_), padding_);
      });
      made_ = end;
      batch_ *= 2;
    }
    return turns_[rank];
  }

 private:
  const std::vector<ChartLayout>& charts_;
  const std::vector<std::size_t>& order_;
  double density_;
  int padding_;
  std::vector<ChartTurns> turns_;
  std::size_t made_ = 0;
  std::size_t batch_ = 8;  // first attempts that fail usually do so within a few charts
};

Attempt try_density(const std::vector<ChartLayout>& charts, double density,
                    const PackOptions& options) {
  Attempt attempt;
  // Quick refusals before rasterising (huge densities would make huge masks): a chart longer
  // than the free side, or more chart area than free map area, cannot fit.
  const double free_side = options.map_size - 2.0 * options.padding;
  double area = 0.0;
  for (const ChartLayout& chart : charts) {
    glm::dvec2 extent(0.0);
    for (const glm::dvec2& t : chart.uv) extent = glm::max(extent, t);
    if (std::max(extent.x, extent.y) * density > free_side) return attempt;
    area += uv_area(chart) * density * density;
  }
  if (area > free_side * free_side) return attempt;
  attempt.sizes.reserve(charts.size());
  for (const ChartLayout& chart : charts) attempt.sizes.push_back(footprint_size(chart, density));
  // Biggest first: longest side, then area, then chart index.
  std::vector<std::size_t> order(charts.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const FootprintSize& fa = attempt.sizes[a];
    const FootprintSize& fb = attempt.sizes[b];
    const int sa = std::max(fa.width, fa.height), sb = std::max(fb.width, fb.height);
    if (sa != sb) return sa > sb;
    const long long aa = static_cast<long long>(fa.width) * fa.height;
    const long long ab = static_cast<long long>(fb.width) * fb.height;
    if (aa != ab) return aa > ab;
    return a < b;
  });
  LazyTurns turns(charts, order, density, options.padding);
  attempt.fits = place_charts([&](std::size_t rank) -> const ChartTurns& { return turns(rank); },
                              order, options.map_size, options.padding, attempt.placements);
  return attempt;
}

void apply(std::vector<ChartLayout>& charts, const Attempt& attempt, double density, int map_size) {
  const double map = static_cast<double>(map_size);
  for (std::size_t i = 0; i < charts.size(); ++i) {
    const FootprintSize& fp = attempt.sizes[i];
    const Placement& at = attempt.placements[i];
    for (glm::dvec2& t : charts[i].uv) {
      const TexelPoint p = turn_texel(t.x * density, t.y * density, at.turn, fp.width, fp.height);
      t = glm::dvec2((p.x + at.x) / map, (p.y + at.y) / map);
    }
  }
}

}  // namespace

PackResult pack_charts(std::vector<ChartLayout>& charts, const PackOptions& options) {
  double total_area = 0.0;
  for (ChartLayout& chart : charts) {
    orient_to_minimal_box(chart);
    total_area += uv_area(chart);
  }
  PackResult result;
  const double map = static_cast<double>(options.map_size);
  if (options.texels_per_unit > 0.0) {
    const Attempt attempt = try_density(charts, options.texels_per_unit, options);
    result.attempts = 1;
    if (!attempt.fits) {
      const double texels = total_area * options.texels_per_unit * options.texels_per_unit;
      throw core::Error(
          "uv atlas", "the charts do not fit a " + std::to_string(options.map_size) + "^2 map at " +
                          std::to_string(options.texels_per_unit) +
                          " texels per unit (they cover " +
                          std::to_string(static_cast<long long>(texels)) +
                          " texels without padding): use a bigger map or a lower density");
    }
    apply(charts, attempt, options.texels_per_unit, options.map_size);
    result.texels_per_unit = options.texels_per_unit;
    return result;
  }
  // The density at which the charts alone would cover the whole map cannot fit; search down.
  double high = total_area > 0.0 ? map / std::sqrt(total_area) : map;
  double low = 0.0;
  Attempt best;
  double density = 0.825 * high;  // about 68 % packing, what the packer usually reaches
  while (result.attempts < kMaxAttempts) {
    Attempt attempt = try_density(charts, density, options);
    ++result.attempts;
    if (attempt.fits) {
      low = density;
      best = std::move(attempt);
      break;
    }
    high = density;
    density *= result.attempts < 4 ? 0.92 : 0.7;  // small steps first, then faster
  }
  if (!best.fits) {
    throw core::Error("uv atlas", std::to_string(charts.size()) + " charts with " +
                                      std::to_string(options.padding) +
                                      " texels of padding do not fit a " +
                                      std::to_string(options.map_size) +
                                      "^2 map: use a bigger map or less padding");
  }
  while (high / low > kDensityPrecision && result.attempts < kMaxAttempts) {
    const double mid = std::sqrt(low * high);
    Attempt attempt = try_density(charts, mid, options);
    ++result.attempts;
    if (attempt.fits) {
      low = mid;
      best = std::move(attempt);
    } else {
      high = mid;
    }
  }
  // The packer is greedy, so fitting is not monotonic in the density: a second pass probes a
  // few densities above the bisection's limit and keeps the densest that fits.
  const double limit = low;
  for (int step = 1; step <= kProbesAbove && result.attempts < kMaxAttempts; ++step) {
    const double probe = limit * (1.0 + kProbeStep * step);
    Attempt attempt = try_density(charts, probe, options);
    ++result.attempts;
    if (attempt.fits) {
      low = probe;
      best = std::move(attempt);
    }
  }
  apply(charts, best, low, options.map_size);
  result.texels_per_unit = low;
  return result;
}

}  // namespace texgen::surfaces::detail
