#pragma once
/// \file
/// The sRGB transfer function's inverse (IEC 61966-2-1), shared by everything that reads
/// sRGB-encoded images (texture-set basecolors, exemplars, environment maps, stitched tiles).

#include <cmath>

namespace texgen::core {

/// Linear value of an sRGB-encoded value in [0, 1] (not clamped: callers clamp when their
/// input may leave the range).
inline double srgb_to_linear(double encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

}  // namespace texgen::core
