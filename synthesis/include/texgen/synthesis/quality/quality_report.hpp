#pragma once
/// \file
/// Quality figures of a synthesised texture against its exemplar, neural-net free: patch
/// coherence and completeness (Simakov et al. 2008), verbatim copying and exemplar usage read
/// from the nearest-neighbour field, and histogram and spectrum distances. The definitions are
/// exactly those of the project's yardstick `texmetrics` (shared/tools/texmetrics.cpp); the
/// nearest neighbours are exact too, found with pruning instead of brute force: lower bounds
/// from the patches' principal-component coordinates (a k-d tree over them, then the
/// coordinates of each candidate) widened by their rounding allowances, and partial-distance
/// early exit.

#include <string>

#include <OpenImageIO/imagebuf.h>
#include <nlohmann/json_fwd.hpp>

namespace texgen::synthesis {

/// A copy region counts as verbatim copying from this area on, in patch positions (one
/// 16x16 block).
inline constexpr int kCopyRegionMinArea = 256;

/// How the figures are measured.
struct QualityOptions {
  /// Side of the square neighbourhoods (patches) compared, in pixels: odd, >= 3. Default 7,
  /// texmetrics' k. Both images must be at least this wide and high.
  int patch = 7;
};

/// The figures. "Patches" are the k x k RGB neighbourhoods lying fully inside an image (no
/// wrap-around); a patch distance is the mean squared difference over its k*k*3 values.
struct QualityReport {
  /// Mean over output patches of the distance to the nearest exemplar patch; >= 0, lower is
  /// better (0: every output patch occurs in the exemplar).
  double coherence = 0;
  /// Mean over exemplar patches of the distance to the nearest output patch; >= 0, lower is
  /// better (0: the output shows every exemplar patch).
  double completeness = 0;
  /// Fraction in [0,1] of output patch positions inside 4-connected regions of identical
  /// nearest-neighbour offset (output position minus exemplar position) with an area of at
  /// least kCopyRegionMinArea positions: verbatim copying. texmetrics' copy_frac_16.
  double copy_fraction = 0;
  /// The largest such region (whatever its area) as a fraction in (0,1] of the positions.
  double max_copy = 0;
  /// Mean over output positions of the area of the region holding it, in positions (>= 1).
  double mean_copy_region = 0;
  /// Entropy of how often each exemplar patch is an output patch's nearest neighbour,
  /// normalised to [0,1] by log(#exemplar patches): 1 = uniform use (1 also when the
  /// exemplar has a single patch).
  double usage_entropy = 0;
  /// Fraction in [0,1] of exemplar patches that are no output patch's nearest neighbour.
  double unused = 0;
  /// Mean over R, G, B of the Wasserstein-1 distance between the two images' value
  /// histograms (256 bins, value v in bin lround(255 v), clamped to [0,255]), in units of the
  /// [0,1] value range; lower is better.
  double hist_w1 = 0;
  /// RMS difference of the radially averaged log10 power spectra of the luminance
  /// 0.299 R + 0.587 G + 0.114 B (mean removed, 32 radial bins up to the Nyquist radius 0.5
  /// cycles/pixel, bin 0 with DC dropped: 31 bins, powers floored at 1e-12), in decades;
  /// lower is better. texmetrics' spec_dist.
  double spectrum_distance = 0;
  int patch = 7;  ///< the patch side k the figures were measured with
};

/// JSON object with texmetrics' key names: k, coherence, completeness, copy_frac_16,
/// max_copy, mean_copy_region, usage_entropy, unused, hist_w1, spec_dist (full precision).
void to_json(nlohmann::json& j, const QualityReport& report);

/// Measures `output` against `exemplar`. Both images: values are the encoded (sRGB) values in
/// [0,1], as read from PNG, of any pixel type (read as float); 3 or more channels use the
/// first three, 1 or 2 channels are grey (the first channel, replicated to RGB, which gives
/// the same figures as the 3-channel replica). Exact: each nearest neighbour is the patch of
/// least distance, ties going to the lowest row-major index, as brute force would find;
/// parallel (TBB) with results independent of the thread count.
/// Throws core::Error when the patch side is even or below 3, when an image is empty,
/// narrower or lower than the patch, or holds a non-finite value.
QualityReport measure_quality(const OIIO::ImageBuf& exemplar, const OIIO::ImageBuf& output,
                              const QualityOptions& options = {});

/// One line per figure (its JSON key, what it measures, whether lower or higher is better),
/// for `texgen synth --help`.
std::string describe_quality_figures();

}  // namespace texgen::synthesis
