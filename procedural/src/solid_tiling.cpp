// Rounding of frequencies and lacunarities for tileable solid textures.

#include "solid_tiling.h"

#include <algorithm>
#include <cmath>

namespace texgen::procedural::solid_impl {
namespace {
constexpr double kMaxCycles = 1073741824.0;  // 2^30: the noise API's largest period
}

std::int32_t cycles_per_period(double frequency, double period) {
  const double cycles = std::clamp(std::round(frequency * period), 1.0, kMaxCycles);
  return static_cast<std::int32_t>(cycles);
}

double frequency_for_period(double frequency, double period) {
  if (period <= 0.0) return frequency;
  return static_cast<double>(cycles_per_period(frequency, period)) / period;
}

double linear_frequency_for_period(double frequency, double period) {
  if (period <= 0.0) return frequency;
  return std::clamp(std::round(frequency * period), -kMaxCycles, kMaxCycles) / period;
}

double lacunarity_for_period(double lacunarity, double period) {
  if (period <= 0.0) return lacunarity;
  return std::max(2.0, std::round(lacunarity));
}

double wrap_to_period(double x, double period) {
  const double wrapped = x - period * std::floor(x / period);
  return wrapped < period ? wrapped : 0.0;  // x slightly below a multiple can round up
}

}  // namespace texgen::procedural::solid_impl
