#pragma once
/// \file
/// Every figure of `texgen bench render`: the printed table (each figure beside its target)
/// and the JSON document (keys primary_mrays_1t, shadow_mrays_1t, primary_mrays_2t,
/// preview_1024_s, povray_s, texgen_same_scene_s, ratio_vs_povray, plus details).

#include <cstddef>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "bench_render_charts.hpp"
#include "bench_render_comparison.hpp"
#include "bench_render_rays.hpp"

namespace texgen::bench {

/// The textured-mesh preview figure.
struct PreviewFigure {
  int size = 0;
  double seconds = 0.0;  ///< median wall time of render_preview
  std::size_t primary_rays = 0;
  std::size_t shadow_rays = 0;
};

/// One whole run.
struct BenchRenderResult {
  std::string mesh;  ///< path or "sphere"
  std::size_t triangles = 0;
  int map_size = 0;
  double atlas_seconds = 0.0;  ///< one-off setup, not a benchmark figure
  double bake_seconds = 0.0;   ///< one-off setup, not a benchmark figure
  int repeats = 0;
  unsigned threads_available = 0;
  std::string load_before, load_after;  ///< /proc/loadavg's 1/5/15-minute averages
  RayThroughput rays;
  PreviewFigure preview;
  ComparisonResult comparison;
  std::optional<SppChart> spp_chart;
  std::optional<DirectChart> direct_chart;
  std::filesystem::path preview_image;  ///< written with --images
  double wall_seconds = 0.0;            ///< the whole run
};

/// "0.52 0.61 0.80" from /proc/loadavg, or "unknown".
std::string load_average();

/// The figures with their targets, then the charts' rows, as text for stdout.
std::string format_table(const BenchRenderResult& result);

/// Every figure and detail; missing measurements are null with a note beside them.
nlohmann::json to_json(const BenchRenderResult& result);

}  // namespace texgen::bench
