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
  std::vector<ChartRow> chart;  ///< empty unless the chart was requested
  ChartScene chart_scene;       ///< what the chart rendered
};

/// JSON with keys fbm4_msps_1t, fbm4_msps_2t, libnoise_msps_1t, ratio_vs_libnoise,
/// gradient_cost_ratio, single_point_msps_1t, single_point_vs_libnoise, simd_target,
/// repeats, points, batch_passes, threads_available (libnoise figures null without libnoise), and
/// "chart": [{method, spp, ms, rms_error}] plus "chart_size" when the chart ran.
nlohmann::json to_json(const NoiseBenchResult& result);

/// A readable table of every figure, with the targets the project aims for.
std::string format_table(const NoiseBenchResult& result);

/// The speed-vs-accuracy chart: RMS error against milliseconds, one series per method.
LogLogPlot chart_plot(const NoiseBenchResult& result);

}  // namespace texgen::bench
