#include "atlas/packing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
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
// The real map is tried at the estimate, then in steps of kProbeStep up while the charts fit
// (kFineSteps at most) or down until they do (kFineSteps such steps, then faster). On the
// shared meshes and the bunny bench most first fits came at the estimate and the step above
// failed: starting 2 steps above the estimate and going down (as before) cost two failed
// attempts on the real map where going up costs one, and packed no better (1.0-1.024 times
// lower: elephant-with-holes 0.673 where going up gives 0.690).
constexpr double kProbeStep = 0.012;
constexpr int kFineSteps = 8;
// Maps at least this big are searched on a map of half the size first.
constexpr int kMinCoarseMap = 256;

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

// Rotation angles tried per chart, spread over a quarter turn (each then in its 4 quarter
// turns): the minimal box, and 45 degrees from it. Measured on the shared meshes (1024^2,
// 2 texels of padding, sprawling charts split): median packing 0.723 -> 0.740 against the
// minimal box alone (cow 0.706 -> 0.758).
constexpr int kAngles = 2;

// What the packer rasterises of a chart: its outline, and its uvs in every rotation angle
// tried (the minimal box first), each starting at (0, 0).
struct ChartShape {
  std::vector<std::array<std::uint32_t, 2>> outline;
  std::vector<std::vector<glm::dvec2>> poses;
};

std::vector<ChartShape> make_shapes(const std::vector<ChartLayout>& charts) {
  std::vector<ChartShape> shapes(charts.size());
  tbb::parallel_for(std::size_t{0}, charts.size(), [&](std::size_t c) {
    shapes[c].outline = chart_outline(charts[c].corners);
    shapes[c].poses.push_back(charts[c].uv);
    for (int a = 1; a < kAngles; ++a) {
      shapes[c].poses.push_back(
          rotated_to_origin(charts[c].uv, 0.5 * std::numbers::pi * a / kAngles));
    }
  });
  return shapes;
}

// The turned footprints (every pose, every quarter turn) of the charts in placement order,
// rasterised on demand in batches (in parallel; each is a pure function of its chart, so the
// thread count changes nothing).
class LazyTurns {
 public:
  LazyTurns(const std::vector<ChartShape>& shapes, const std::vector<std::size_t>& order,
            double density, int padding)
      : shapes_(shapes),
        order_(order),
        density_(density),
        padding_(padding),
        turns_(order.size()) {}

  const ChartTurns& operator()(std::size_t rank) {
    if (rank >= made_) {
      const std::size_t end = std::min(order_.size(), std::max(rank + 1, made_ + batch_));
      tbb::parallel_for(made_, end, [&](std::size_t r) {
        const std::size_t c = order_[r];
        for (const std::vector<glm::dvec2>& uv : shapes_[c].poses) {
          add_chart_turns(chart_footprint(shapes_[c].outline, uv, density_), padding_, turns_[r]);
        }
      });
      made_ = end;
      batch_ *= 2;
    }
    return turns_[rank];
  }

 private:
  const std::vector<ChartShape>& shapes_;
  const std::vector<std::size_t>& order_;
  double density_;
  int padding_;
  std::vector<ChartTurns> turns_;
  std::size_t made_ = 0;
  std::size_t batch_ = 8;  // first attempts that fail usually do so within a few charts
};

Attempt try_density(const std::vector<ChartLayout>& charts, const std::vector<ChartShape>& shapes,
                    double density, const PackOptions& options) {
  Attempt attempt;
  // Quick refusals before rasterising (huge densities would make huge masks): a chart longer
  // than the free side, or more chart area than free map area, cannot fit.
  const double free_side = options.map_size - 2.0 * options.padding;
  double area = 0.0;
  for (std::size_t c = 0; c < charts.size(); ++c) {
    double shortest = std::numeric_limits<double>::infinity();  // longest side, best pose
    for (const std::vector<glm::dvec2>& uv : shapes[c].poses) {
      glm::dvec2 extent(0.0);
      for (const glm::dvec2& t : uv) extent = glm::max(extent, t);
      shortest = std::min(shortest, std::max(extent.x, extent.y));
    }
    if (shortest * density > free_side) return attempt;
    area += uv_area(charts[c]) * density * density;
  }
  if (area > free_side * free_side) return attempt;
  attempt.sizes.reserve(charts.size());
  for (const ChartLayout& chart : charts) {
    attempt.sizes.push_back(footprint_size(chart.uv, density));
  }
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
  LazyTurns turns(shapes, order, density, options.padding);
  attempt.fits = place_charts([&](std::size_t rank) -> const ChartTurns& { return turns(rank); },
                              order, options.map_size, options.padding, attempt.placements);
  return attempt;
}

void apply(std::vector<ChartLayout>& charts, const std::vector<ChartShape>& shapes,
           const Attempt& attempt, double density, int map_size) {
  const double map = static_cast<double>(map_size);
  for (std::size_t i = 0; i < charts.size(); ++i) {
    const Placement& at = attempt.placements[i];
    const std::vector<glm::dvec2>& uv = shapes[i].poses[static_cast<std::size_t>(at.turn / 4)];
    const FootprintSize fp = footprint_size(uv, density);
    for (std::size_t v = 0; v < uv.size(); ++v) {
      const TexelPoint p =
          turn_texel(uv[v].x * density, uv[v].y * density, at.turn % 4, fp.width, fp.height);
      charts[i].uv[v] = glm::dvec2((p.x + at.x) / map, (p.y + at.y) / map);
    }
  }
}

core::Error too_many_charts(std::size_t charts, const PackOptions& options) {
  return core::Error("uv atlas",
                     std::to_string(charts) + " charts with " + std::to_string(options.padding) +
                         " texels of padding do not fit a " + std::to_string(options.map_size) +
                         "^2 map: use a bigger map or less padding");
}

// The largest density (to kDensityPrecision) at which the charts fit the map of `options`,
// by bisection; throws when they fit at no density.
double bisect_density(const std::vector<ChartLayout>& charts, const std::vector<ChartShape>& shapes,
                      double total_area, const PackOptions& options, int& attempts) {
  const double map = static_cast<double>(options.map_size);
  // The density at which the charts alone would cover the whole map cannot fit; search down.
  double high = total_area > 0.0 ? map / std::sqrt(total_area) : map;
  double low = 0.0;
  double density = 0.86 * high;  // about 74 % packing, what the packer usually reaches
  while (attempts < kMaxAttempts) {
    const bool fits = try_density(charts, shapes, density, options).fits;
    ++attempts;
    if (fits) {
      low = density;
      break;
    }
    high = density;
    density *= attempts < 4 ? 0.92 : 0.7;  // small steps first, then faster
  }
  if (!(low > 0.0)) throw too_many_charts(charts.size(), options);
  while (high / low > kDensityPrecision && attempts < kMaxAttempts) {
    const double mid = std::sqrt(low * high);
    const bool fits = try_density(charts, shapes, mid, options).fits;
    ++attempts;
    (fits ? low : high) = mid;
  }
  return low;
}

}  // namespace

PackResult pack_charts(std::vector<ChartLayout>& charts, const PackOptions& options) {
  double total_area = 0.0;
  for (ChartLayout& chart : charts) {
    orient_to_minimal_box(chart);
    total_area += uv_area(chart);
  }
  const std::vector<ChartShape> shapes = make_shapes(charts);
  PackResult result;
  if (options.texels_per_unit > 0.0) {
    const Attempt attempt = try_density(charts, shapes, options.texels_per_unit, options);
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
    apply(charts, shapes, attempt, options.texels_per_unit, options.map_size);
    result.texels_per_unit = options.texels_per_unit;
    return result;
  }
  // The density limit is first found on a map of half the size (half the padding, a quarter
  // of the texels: cheap attempts), then probed on the real map from a few steps above it
  // down, the densest that fits kept (the greedy packer is not monotonic in the density).
  PackOptions coarse = options;
  double estimate = 0.0;
  if (options.map_size >= kMinCoarseMap) {
    coarse.map_size = options.map_size / 2;
    coarse.padding = (options.padding + 1) / 2;
    estimate = 2.0 * bisect_density(charts, shapes, total_area, coarse, result.attempts);
  } else {
    estimate = bisect_density(charts, shapes, total_area, options, result.attempts);
  }
  Attempt best;
  double low = 0.0;
  double probe = estimate;
  for (int step = 0; result.attempts < kMaxAttempts; ++step) {
    Attempt attempt = try_density(charts, shapes, probe, options);
    ++result.attempts;
    if (attempt.fits) {
      low = probe;
      best = std::move(attempt);
      break;
    }
    // Fine steps below the estimate, then faster: the search always ends with a fit.
    probe /= step < kFineSteps ? 1.0 + kProbeStep : 1.1;
  }
  // A fit at the estimate: up while the charts still fit.
  for (int step = 0; low == estimate && step < kFineSteps && result.attempts < kMaxAttempts;
       ++step) {
    probe = low * (1.0 + kProbeStep);
    Attempt attempt = try_density(charts, shapes, probe, options);
    ++result.attempts;
    if (!attempt.fits) break;
    best = std::move(attempt);
    low = probe;
  }
  if (!best.fits) throw too_many_charts(charts.size(), options);
  apply(charts, shapes, best, low, options.map_size);
  result.texels_per_unit = low;
  return result;
}

}  // namespace texgen::surfaces::detail
