#pragma once
// Band-limiting of the non-noise terms of a pattern (marble's veins, wood's rings): a
// periodic term of `frequency` cycles/unit seen through a filter `footprint` units wide
// fades to its mean before it would alias.

#include <algorithm>

namespace texgen::procedural::solid_impl {

/// Weight of a periodic term: 1 up to 4 filter widths per cycle, smoothly down to 0 at 2
/// per cycle (the Nyquist limit) and beyond. `footprint` 0 gives 1.
inline float band_limit_weight(double frequency, float footprint) {
  const double cycles_per_footprint = frequency * static_cast<double>(footprint);
  const double x = std::clamp((0.5 - cycles_per_footprint) / 0.25, 0.0, 1.0);
  return static_cast<float>(x * x * (3.0 - 2.0 * x));
}

}  // namespace texgen::procedural::solid_impl
