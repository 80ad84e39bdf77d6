#pragma once
/// \file
/// The results of `texgen bench noise` and their three renderings: a table for people,
/// JSON for scripts, an SVG chart of speed against accuracy.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "accuracy_chart.hpp"
#include "noise_throughput.hpp"
#include "svg_plot.hpp"

namespace texgen::bench {

/// Everything one run measured. Throughputs are medians, in Msamples/s.
struct NoiseBenchResult {
  std::size_t points = 0;
  int repeats = 0;
  int batch_passes = 1;  ///< walks of the grid per timed batch round
  unsigned threads_available = 0;
  std::string simd_target;
  ThroughputResult throughput;
  /// The same noise on positions the one-cell shortcut does not line up with: a grid of
  /// `positions_points` points whose width is not a power of two (1000 x 1000 by default),
  /// and as many atlas texel positions of a mesh surface (`surface_source`).
  std::size_t positions_points = 0;
  std::optional<PointSetThroughput> grid;
  std::optional<PointSetThroughput> surface;
  std::string surface_source;
  int surface_atlas_size = 0;
  std::vector<ChartRow> chart;  ///< empty unless the chart was requested
  ChartScene chart_scene;       ///< what the chart rendered
};

/// JSON with keys fbm4_msps_1t, fbm4_msps_2t, libnoise_msps_1t, ratio_vs_libnoise,
/// gradient_cost_ratio, single_point_msps_1t, single_point_vs_libnoise, simd_target,
/// repeats, points, batch_passes, threads_available, and, when measured, fbm4_msps_1t_grid1000,
/// libnoise_msps_1t_grid1000, ratio_vs_libnoise_grid1000, fbm4_msps_1t_surface,
/// libnoise_msps_1t_surface, ratio_vs_libnoise_surface, positions_points, surface_mesh,
/// surface_atlas_size (libnoise figures null without libnoise), and
/// "chart": [{method, spp, ms, rms_error}] plus "chart_size" when the chart ran.
nlohmann::json to_json(const NoiseBenchResult& result);

/// A readable table of every figure, with the targets the project aims for.
std::string format_table(const NoiseBenchResult& result);

/// The speed-vs-accuracy chart: RMS error against milliseconds, one series per method.
LogLogPlot chart_plot(const NoiseBenchResult& result);

}  // namespace texgen::bench
