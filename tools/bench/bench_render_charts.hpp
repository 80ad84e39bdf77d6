#pragma once
/// \file
/// The renderer's speed-against-accuracy charts: samples per pixel (error and time against a
/// high-spp reference) and procedural direct mode against baked maps of several sizes.

#include <functional>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>

#include "bench_render_scenes.hpp"
#include "svg_plot.hpp"

namespace texgen::bench {

/// RMS over every pixel and colour channel of the difference of two linear-RGB images of
/// the same size (values in [0, 1]). Throws core::Error for different sizes.
double rms_difference(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b);

/// One point of the spp chart.
struct SppRow {
  int spp = 1;
  double seconds = 0.0;    ///< median wall time of the render, kBenchThreads threads
  double rms_error = 0.0;  ///< against the reference, linear RGB
};

/// The baked preview of the textured scene (studio lights, bump) at spp 1, 2, 4, ..., 32.
struct SppChart {
  int size = 0;           ///< frame edge in pixels
  int reference_spp = 0;  ///< samples per pixel of the reference image
  double reference_seconds = 0.0;
  std::vector<SppRow> rows;
};

/// Renders the reference once, then times (median of `repeats`) and scores each spp.
/// `after_step` (may be empty) runs after the reference and after each spp.
SppChart run_spp_chart(const TexturedBenchScene& scene, int size, int reference_spp, int repeats,
                       const std::function<void()>& after_step);

/// One point of the direct-vs-baked chart.
struct DirectRow {
  std::string method;  ///< "direct" or "baked"
  int spp = 1;
  int map_size = 0;             ///< baked: texels per side; direct: 0
  double bake_seconds = 0.0;    ///< baked: atlas bake + MIP pyramids (median); direct: 0
  double render_seconds = 0.0;  ///< median wall time of the render
  double total_seconds() const { return bake_seconds + render_seconds; }
  double rms_difference = 0.0;  ///< against the direct reference, linear RGB
  /// Baked: against direct mode at the same spp (the same rays), so only the maps' share of
  /// the difference remains. Direct: 0.
  double rms_vs_direct_same_spp = 0.0;
};

/// Direct mode (the field evaluated at every hit, footprint-filtered) against the same field
/// baked into the scene's uv atlas at each of `bake_sizes`, all compared with a direct
/// render at `reference_spp`.
struct DirectChart {
  int size = 0;
  int reference_spp = 0;
  double reference_seconds = 0.0;
  std::vector<DirectRow> rows;
};

/// Direct at 1 and 4 spp and baked at 1 spp per bake size; `after_step` (may be empty)
/// runs after the reference and after each row.
DirectChart run_direct_chart(const TexturedBenchScene& scene, int size, int reference_spp,
                             const std::vector<int>& bake_sizes, int repeats,
                             const std::function<void()>& after_step);

/// The charts as log-log plots (RMS against milliseconds). Points with a zero error are
/// left out (a log axis cannot show them).
LogLogPlot spp_plot(const SppChart& chart, const std::string& scene_name);
LogLogPlot direct_plot(const DirectChart& chart, const std::string& scene_name);

}  // namespace texgen::bench
