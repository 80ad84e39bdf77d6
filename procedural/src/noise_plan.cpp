// Flattens a NoiseSpec into per-octave constants for the kernels.

#include "noise_plan.h"

#include <algorithm>
#include <cmath>

#include "noise_moments.h"

namespace texgen::procedural::detail {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// 32-bit key of one octave of one stream (stream 0 = main noise, 1.. = warp components).
std::uint32_t octave_key(std::uint64_t seed, std::uint64_t stream, int octave, int dimensions) {
  const std::uint64_t mixed =
      splitmix64(splitmix64(seed) ^ splitmix64((stream << 8) | static_cast<std::uint64_t>(octave)));
  auto key = static_cast<std::uint32_t>(mixed >> 32);
  // The kernels hash hi32 + kMagicHighWord instead of hi32: cancel that constant here.
  for (int axis = 0; axis < dimensions; ++axis) key -= kMagicHighWord * kPrimeHigh[axis];
  return key;
}

float term_mean(const BasisParams& basis, Fractal kind, double ridge_offset) {
  const BasisMoments m = basis_moments(basis);
  switch (kind) {
    case Fractal::none:
    case Fractal::fbm:
      return static_cast<float>(m.mean);
    case Fractal::turbulence:
      return static_cast<float>(m.mean_abs);
    case Fractal::ridged:
      return static_cast<float>(ridge_offset * ridge_offset - 2.0 * ridge_offset * m.mean_abs +
                                m.mean_square);
  }
  return 0.0f;
}

/// Copies plan.octaves into plan.columns; slots past the last octave repeat it, amplitude 0.
void fill_columns(FractalPlan& plan) {
  OctaveColumns& c = plan.columns;
  for (int slot = 0; slot < kOctaveSlots; ++slot) {
    const int k = std::min(slot, std::max(plan.octave_count - 1, 0));
    const OctavePlan& octave = plan.octaves[static_cast<std::size_t>(k)];
    const auto s = static_cast<std::size_t>(slot);
    c.frequency[s] = octave.frequency;
    c.frequency_f[s] = octave.frequency_f;
    c.amplitude[s] = slot < plan.octave_count ? octave.amplitude : 0.0f;
    c.key[s] = octave.key;
    for (std::size_t axis = 0; axis < 4; ++axis) {
      c.period[axis][s] = octave.period[axis];
      c.inv_period[axis][s] = octave.inv_period[axis];
    }
  }
}

}  // namespace

FractalPlan make_fractal_plan(const BasisParams& basis, Fractal kind, double frequency,
                              double octaves, double lacunarity, double gain, double ridge_offset,
                              std::uint64_t stream, const std::array<double, 4>& base_period) {
  FractalPlan plan;
  plan.basis = basis.kind;
  plan.dimensions = basis.dimensions;
  plan.kind = kind;
  plan.distance = basis.distance;
  plan.feature = basis.feature;
  plan.jitter = basis.jitter;
  plan.ridge_offset = static_cast<float>(ridge_offset);
  for (std::size_t axis = 0; axis < 4; ++axis) {
    plan.periodic_axis[axis] = static_cast<int>(axis) < basis.dimensions && base_period[axis] > 0.0;
    plan.periodic = plan.periodic || plan.periodic_axis[axis];
  }
  plan.doubling = lacunarity == 2.0;

  const bool single = kind == Fractal::none;
  const double whole = single ? 1.0 : std::floor(octaves);
  const double fraction = single ? 0.0 : octaves - whole;
  plan.octave_count = static_cast<int>(whole) + (fraction > 0.0 ? 1 : 0);

  double amplitude = 1.0;
  double amplitude_sum = 0.0;
  double octave_frequency = frequency;
  double period_scale = 1.0;
  for (int k = 0; k < plan.octave_count; ++k) {
    OctavePlan& octave = plan.octaves[static_cast<std::size_t>(k)];
    const double weight = (k == static_cast<int>(whole)) ? amplitude * fraction : amplitude;
    octave.frequency = octave_frequency;
    octave.frequency_f = static_cast<float>(octave_frequency);
    octave.amplitude = static_cast<float>(weight);
    amplitude_sum += static_cast<double>(octave.amplitude);
    octave.key = octave_key(basis.seed, stream, k, basis.dimensions);
    for (std::size_t axis = 0; axis < 4; ++axis) {
      const double period = base_period[axis] * period_scale;
      octave.period[axis] = period;
      octave.inv_period[axis] = period > 0.0 ? 1.0 / period : 0.0;
    }
    amplitude *= gain;
    octave_frequency *= lacunarity;
    period_scale *= lacunarity;
  }
  if (single) {
    plan.normalisation = 1.0f;
  } else {
    plan.normalisation = amplitude_sum > 0.0 ? static_cast<float>(1.0 / amplitude_sum) : 0.0f;
  }
  fill_columns(plan);
  plan.term_mean = term_mean(basis, kind, ridge_offset);
  plan.mean_total = static_cast<float>(static_cast<double>(plan.term_mean) * amplitude_sum);
  return plan;
}

NoisePlan make_plan(const NoiseSpec& spec) {
  validate(spec);
  std::array<double, 4> period{};
  for (std::size_t axis = 0; axis < 4; ++axis) {
    period[axis] = static_cast<int>(axis) < spec.basis.dimensions
                       ? static_cast<double>(spec.basis.period[axis])
                       : 0.0;
  }
  NoisePlan plan;
  const FractalParams& f = spec.fractal;
  plan.main = make_fractal_plan(spec.basis, f.kind, f.frequency, f.octaves, f.lacunarity, f.gain,
                                f.ridge_offset, 0, period);
  plan.warped = spec.warp.amplitude > 0.0 && spec.warp.octaves > 0.0;
  plan.warp_amplitude = spec.warp.amplitude;
  plan.warp_amplitude_f = static_cast<float>(spec.warp.amplitude);
  if (plan.warped) {
    // The warp's lattice period in its own first-octave cells (validate() made it integral).
    std::array<double, 4> warp_period{};
    const double ratio = spec.warp.frequency / f.frequency;
    for (std::size_t axis = 0; axis < 4; ++axis)
      warp_period[axis] = std::round(period[axis] * ratio);
    for (int axis = 0; axis < spec.basis.dimensions; ++axis) {
      plan.warp[static_cast<std::size_t>(axis)] = make_fractal_plan(
          spec.basis, Fractal::fbm, spec.warp.frequency, spec.warp.octaves, f.lacunarity, f.gain,
          f.ridge_offset, static_cast<std::uint64_t>(axis) + 1, warp_period);
    }
  }
  return plan;
}

}  // namespace texgen::procedural::detail
