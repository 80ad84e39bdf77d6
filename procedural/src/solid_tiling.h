#pragma once
// What tileable solid textures need: frequencies with a whole number of cycles per tile
// period, integer lacunarities, and coordinates wrapped into one period.

#include <cstdint>

namespace texgen::procedural::solid_impl {

/// Whole cycles of `frequency` (cycles/unit) per `period` (units > 0), at least 1.
std::int32_t cycles_per_period(double frequency, double period);

/// `frequency` rounded to the nearest whole, non-zero number of cycles per `period`;
/// unchanged when `period` is 0 (aperiodic).
double frequency_for_period(double frequency, double period);

/// Like frequency_for_period, but 0 cycles are allowed (for a linear term that may vanish).
double linear_frequency_for_period(double frequency, double period);

/// `lacunarity` rounded to the nearest integer >= 2 when `period` > 0, else unchanged:
/// every octave then has whole cycles per period.
double lacunarity_for_period(double lacunarity, double period);

/// `x` wrapped into [0, period) (period > 0). Exact whenever x / period and the product
/// are (e.g. dyadic x and period), so x and x + period give the same bits.
double wrap_to_period(double x, double period);

}  // namespace texgen::procedural::solid_impl
