#pragma once
/// \file
/// Where example-based synthesis is known to fail, detected from the exemplar alone so the
/// user hears it before judging the result.

#include <string>
#include <vector>

#include "texgen/synthesis/exemplar/exemplar.hpp"

namespace texgen::synthesis {

/// Figures behind the warnings (luminance of the encoded colour values).
struct ExemplarStatistics {
  /// Standard deviation of the means of a 3x3 grid of blocks over the standard deviation of
  /// the texels: near 0 for a stationary texture, large for a gradient or a single object.
  double block_mean_spread = 0.0;
  /// Share of the luminance variance left after a Gaussian blur of a sixth of the shorter
  /// side: the energy in structures about as large as the exemplar.
  double large_scale_share = 0.0;
  /// Exemplar width and height over the neighbourhood edge (the smaller).
  double neighbourhoods_across = 0.0;
};

/// Thresholds above which a warning is issued (see exemplar_warnings).
inline constexpr double kNonStationarySpread = 0.58;
inline constexpr double kLargeStructureShare = 0.3;
inline constexpr double kFewNeighbourhoods = 2.0;

ExemplarStatistics exemplar_statistics(const Exemplar& exemplar, int neighbourhood);

/// One sentence per failure mode found: fewer than two neighbourhoods across, a
/// non-stationary exemplar (block means spread past kNonStationarySpread), structures about
/// as large as the exemplar (large-scale share past kLargeStructureShare).
std::vector<std::string> exemplar_warnings(const Exemplar& exemplar, int neighbourhood);

}  // namespace texgen::synthesis
