#pragma once
/// \file
/// Internal: the figures that compare whole images, not patches.

#include <vector>

#include "quality/patch_image.hpp"

namespace texgen::synthesis::detail {

/// Mean over R, G, B of the Wasserstein-1 distance between the 256-bin value histograms
/// (value v in bin lround(255 v), clamped), in units of the [0,1] range.
double histogram_w1(const PatchImage& a, const PatchImage& b);

/// The luminance's radially averaged power spectrum, log10, bins 1..31 of 32 up to radius 0.5
/// cycles/pixel (power per bin averaged over its frequencies, floored at 1e-12).
std::vector<double> radial_log_spectrum(const PatchImage& image);

/// RMS difference of the two images' radial_log_spectrum.
double spectrum_distance(const PatchImage& a, const PatchImage& b);

}  // namespace texgen::synthesis::detail
