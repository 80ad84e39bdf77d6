// validate(): every parameter of a NoiseSpec checked against its documented range.

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "texgen/procedural/noise.hpp"

namespace texgen::procedural {
namespace {

constexpr double kMaxOctaves = 24.0;
constexpr double kMaxLatticeCoordinate = 4503599627370496.0 / 2.0;  // 2^51
constexpr std::int32_t kMaxPeriod = 1 << 30;
constexpr double kMaxFrequency = 1e30;

[[noreturn]] void reject(const std::string& parameter, double value, const std::string& range) {
  std::ostringstream message;
  message.precision(17);
  message << "noise parameter " << parameter << " = " << value << " is out of range (" << range
          << ")";
  throw std::invalid_argument(message.str());
}

void require_range(const std::string& parameter, double value, double lo, double hi,
                   const std::string& range) {
  if (!(value >= lo && value <= hi)) reject(parameter, value, range);
}

bool is_integer(double value) {
  return std::isfinite(value) && value == std::floor(value);
}

/// True when `value` is within a relative 1e-9 of an integer (ratios of decimal frequencies).
bool is_nearly_integer(double value) {
  return std::isfinite(value) && std::abs(value - std::round(value)) <= 1e-9 * std::abs(value);
}

void validate_basis(const BasisParams& basis) {
  const bool four_d_ok = basis.kind == Basis::gradient;
  if (basis.dimensions < 2 || basis.dimensions > (four_d_ok ? 4 : 3)) {
    reject("basis.dimensions", basis.dimensions,
           four_d_ok ? "must be 2, 3 or 4" : "must be 2 or 3 for this basis; 4 needs gradient");
  }
  for (int axis = 0; axis < 4; ++axis) {
    const std::int32_t period = basis.period[static_cast<std::size_t>(axis)];
    const std::string name = "basis.period[" + std::to_string(axis) + "]";
    if (period < 0 || period > kMaxPeriod)
      reject(name, period, "must be in 0..2^30, 0 = aperiodic");
    if (period != 0 && axis >= basis.dimensions) {
      reject(name, period, "must be 0 for an axis beyond basis.dimensions");
    }
    if (period != 0 && basis.kind == Basis::simplex) {
      reject(name, period,
             "simplex noise cannot be periodic; use 0, or the gradient, value or cellular basis");
    }
  }
  if (basis.kind == Basis::cellular) {
    require_range("basis.jitter", static_cast<double>(basis.jitter), 0.0, 1.0,
                  "must be in 0..1 cells");
  }
}

void validate_fractal(const FractalParams& fractal, bool periodic) {
  if (!(fractal.frequency > 0.0) || !std::isfinite(fractal.frequency)) {
    reject("fractal.frequency", fractal.frequency, "must be finite and > 0 cycles per unit");
  }
  require_range("fractal.octaves", fractal.octaves, 0.0, kMaxOctaves, "must be in 0..24");
  if (!(fractal.lacunarity > 1.0) || fractal.lacunarity > 16.0) {
    reject("fractal.lacunarity", fractal.lacunarity, "must be in (1, 16]");
  }
  if (periodic && !is_integer(fractal.lacunarity)) {
    reject("fractal.lacunarity", fractal.lacunarity,
           "must be an integer (2, 3, ...) when basis.period is set, so every octave tiles");
  }
  require_range("fractal.gain", fractal.gain, 0.0, 1.0, "must be in 0..1");
  require_range("fractal.ridge_offset", fractal.ridge_offset, 0.0, 2.0, "must be in 0..2");
}

void validate_warp(const NoiseSpec& spec, bool periodic) {
  const WarpParams& warp = spec.warp;
  if (!(warp.amplitude >= 0.0) || !std::isfinite(warp.amplitude)) {
    reject("warp.amplitude", warp.amplitude, "must be finite and >= 0 position units, 0 = off");
  }
  if (!(warp.frequency > 0.0) || !std::isfinite(warp.frequency)) {
    reject("warp.frequency", warp.frequency, "must be finite and > 0 cycles per unit");
  }
  require_range("warp.octaves", warp.octaves, 0.0, kMaxOctaves, "must be in 0..24");
  if (!periodic || warp.amplitude == 0.0) return;
  const double ratio = warp.frequency / spec.fractal.frequency;
  for (int axis = 0; axis < spec.basis.dimensions; ++axis) {
    const double period = spec.basis.period[static_cast<std::size_t>(axis)];
    if (period > 0.0 && !is_nearly_integer(period * ratio)) {
      reject("warp.frequency", warp.frequency,
             "with basis.period set, period * warp.frequency / fractal.frequency must be an "
             "integer on every periodic axis (e.g. warp.frequency = an integer multiple of "
             "fractal.frequency), so the warp tiles too");
    }
  }
}

/// The top octave's frequency must stay representable as a float (the kernels scale
/// gradients and footprints by it).
void validate_top_frequency(const std::string& parameter, double frequency, double octaves,
                            double lacunarity) {
  const double top = frequency * std::pow(lacunarity, std::max(std::ceil(octaves), 1.0) - 1.0);
  if (!(top <= kMaxFrequency)) {
    reject(parameter, frequency,
           "frequency * lacunarity^(octaves - 1) must stay below 1e30 cycles per unit");
  }
}

/// The highest lattice coordinate of a periodic noise must stay exact in a double.
void validate_period_range(const NoiseSpec& spec) {
  const double octaves = std::max(std::ceil(spec.fractal.octaves), 1.0);
  double largest = 0.0;
  for (int axis = 0; axis < spec.basis.dimensions; ++axis) {
    largest =
        std::max(largest, static_cast<double>(spec.basis.period[static_cast<std::size_t>(axis)]));
  }
  if (largest == 0.0) return;
  const double top = largest * std::pow(spec.fractal.lacunarity, octaves - 1.0);
  double warp_top = 0.0;
  if (spec.warp.amplitude > 0.0) {
    warp_top = largest * spec.warp.frequency / spec.fractal.frequency *
               std::pow(spec.fractal.lacunarity, std::max(std::ceil(spec.warp.octaves), 1.0) - 1.0);
  }
  if (std::max(top, warp_top) >= kMaxLatticeCoordinate) {
    reject("basis.period", largest,
           "period * lacunarity^(octaves - 1) must stay below 2^51 lattice cells");
  }
}

}  // namespace

void validate(const NoiseSpec& spec) {
  validate_basis(spec.basis);
  bool periodic = false;
  for (int axis = 0; axis < spec.basis.dimensions; ++axis) {
    periodic = periodic || spec.basis.period[static_cast<std::size_t>(axis)] != 0;
  }
  validate_fractal(spec.fractal, periodic);
  validate_warp(spec, periodic);
  validate_top_frequency("fractal.frequency", spec.fractal.frequency, spec.fractal.octaves,
                         spec.fractal.lacunarity);
  if (spec.warp.amplitude > 0.0) {
    validate_top_frequency("warp.frequency", spec.warp.frequency, spec.warp.octaves,
                           spec.fractal.lacunarity);
  }
  validate_period_range(spec);
}

}  // namespace texgen::procedural
