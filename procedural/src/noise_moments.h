#pragma once
/// \file
/// Internal: tabulated moments of each basis, so octaves faded out by a footprint fall back to
/// the mean of their term instead of to 0 (turbulence, ridged and cellular are not zero-mean).

#include "texgen/procedural/noise.hpp"

namespace texgen::procedural::detail {

/// Moments of one octave of a basis over uniformly distributed positions.
struct BasisMoments {
  double mean = 0.0;         ///< E[n]
  double mean_abs = 0.0;     ///< E[|n|]
  double mean_square = 0.0;  ///< E[n^2]
};

/// Moments of the basis described by `basis` (measured offline, see noise_moments.cpp).
BasisMoments basis_moments(const BasisParams& basis);

}  // namespace texgen::procedural::detail
