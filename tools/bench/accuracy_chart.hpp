#pragma once
/// \file
/// The speed-vs-accuracy experiment: an image of many-octave gradient fBm whose finest
/// octaves alias at the image's resolution, rendered by point sampling, supersampling and
/// band-limiting, each compared with a heavily supersampled (box-filtered) reference.

#include <string>
#include <vector>

#include "texgen/core/progress.hpp"
#include "texgen/procedural/noise.hpp"

namespace texgen::bench {

/// What is rendered. The image covers [0, 1)^2 of the plane z = 0.37; one pixel is
/// 1/size position units wide.
struct ChartScene {
  int size = 256;           ///< image edge in pixels, 8..4096; default 256
  int octaves = 10;         ///< fBm octaves, 1..24; default 10
  int reference_spp = 256;  ///< reference samples per pixel (a square number); default 256
  int repeats = 7;          ///< timed runs per method (median); >= 1
};

/// The noise of the scene: 3D gradient fBm, lacunarity 2, gain 0.5, first-octave frequency
/// size / (4 pi) cycles per unit (0.08 cycles per pixel at any size, incommensurate with the
/// pixel grid so no octave's lattice lines up with pixel centres). Of 10 octaves, the 3rd
/// (0.32 cycles/pixel) is partly faded by a one-pixel footprint and the last 7 lie beyond
/// the Nyquist limit (0.5 cycles/pixel), the finest at 40 cycles per pixel.
procedural::NoiseSpec chart_noise_spec(const ChartScene& scene);

/// One way of rendering the image.
struct ChartMethod {
  std::string name;  ///< e.g. "supersampling"
  int spp = 1;       ///< samples per pixel (a square number: stratified n x n)
  /// Footprint of each sample, in pixel widths: 0 = point samples (all octaves);
  /// 1/sqrt(spp) = band-limited to the sample spacing.
  double footprint_pixels = 0.0;
  bool jittered = true;  ///< stratified jitter; false puts a 1-spp sample at the centre
};

/// The methods the chart compares: point sampling, supersampling 1/4/16/64 spp,
/// band-limited 1 spp, band-limited + 4 spp.
std::vector<ChartMethod> chart_methods();

/// One point of the chart.
struct ChartRow {
  std::string method;
  int spp = 1;
  double ms = 0.0;         ///< median wall time to render the image, 1 thread, milliseconds
  double rms_error = 0.0;  ///< RMS difference from the reference, in noise-value units
};

/// Renders the image with `method` (1 thread): pixel values in row order. Each pixel is the
/// mean of its samples.
std::vector<float> render_chart_image(const ChartScene& scene, const ChartMethod& method);

/// RMS of the per-pixel difference; both images have the same size.
double rms_difference(const std::vector<float>& a, const std::vector<float>& b);

/// Renders the reference once, then times and scores every method of chart_methods().
/// `progress` advances by one per method plus one for the reference.
std::vector<ChartRow> run_accuracy_chart(const ChartScene& scene, core::Progress& progress);

}  // namespace texgen::bench
