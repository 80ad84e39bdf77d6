#pragma once
/// \file
/// Internal: a NoiseSpec flattened into per-octave constants (frequencies, amplitudes, hash
/// keys, lattice periods) so the SIMD kernels only read numbers. Target-independent.

#include <array>
#include <cstdint>

#include "texgen/procedural/noise.hpp"

namespace texgen::procedural::detail {

/// 24 whole octaves plus one fractional octave.
inline constexpr int kMaxOctaves = 25;

/// Hash primes for the low and high 32 bits of each axis' 64-bit lattice index.
inline constexpr std::array<std::uint32_t, 4> kPrimeLow{0x01DDB5E9u, 0x43C4E7CDu, 0x668B592Fu,
                                                        0x3F8A8E47u};
inline constexpr std::array<std::uint32_t, 4> kPrimeHigh{0x9E3779B1u, 0x85EBCA77u, 0xC2B2AE3Du,
                                                         0x27D4EB2Fu};
/// Final multiplier of the corner hash; gradients and values come from its top bits.
inline constexpr std::uint32_t kHashMultiplier = 0x27D4EB2Du;
/// High word of the bits of (1.5 * 2^52 + F): the kernels get hi32(F) as that word minus this.
inline constexpr std::uint32_t kMagicHighWord = 0x43380000u;

/// Band limiting: an octave of frequency f under filter width w keeps weight 1 up to
/// f w = kBandFadeStart and 0 from f w = kBandFadeEnd on (smoothstep between). The fade ends
/// well past the Nyquist limit (f w = 1/2) because gradient noise keeps most of its energy
/// below its lattice frequency: a pixel-wide box filter still passes ~80% of the RMS of an
/// octave at f w = 0.5, and cutting there measured twice the error of point sampling against
/// a supersampled reference (tests/procedural/bandlimit_test.cpp, `texgen bench noise --chart`).
inline constexpr float kBandFadeStart = 0.25f;
inline constexpr float kBandFadeEnd = 2.0f;

/// One octave of a fractal sum.
struct OctavePlan {
  double frequency = 1.0;    ///< lattice cells per position unit
  float frequency_f = 1.0f;  ///< the same as float, for gradients and band limiting
  float amplitude = 1.0f;    ///< weight before normalisation (the fractional octave included)
  /// Seed key of this octave, with the constant part of the high-word hash folded in.
  std::uint32_t key = 0;
  std::array<double, 4> period{0.0, 0.0, 0.0, 0.0};      ///< lattice period per axis, 0 = none
  std::array<double, 4> inv_period{0.0, 0.0, 0.0, 0.0};  ///< 1 / period (0 when aperiodic)
};

/// Octave slots of OctaveColumns: kMaxOctaves rounded up to a whole number of the widest
/// single-point vector (16 lanes), so a kernel may load any group of lanes from slot 0 on.
inline constexpr int kOctaveSlots = 32;

/// The octaves again as structure-of-arrays, for the single-point kernel that evaluates octave
/// k in lane k. Slots past the last octave repeat it with amplitude 0 (they are computed and
/// ignored, so they must stay harmless numbers).
struct OctaveColumns {
  alignas(64) std::array<double, kOctaveSlots> frequency{};
  alignas(64) std::array<float, kOctaveSlots> frequency_f{};
  alignas(64) std::array<float, kOctaveSlots> amplitude{};
  alignas(64) std::array<std::uint32_t, kOctaveSlots> key{};
  alignas(64) std::array<std::array<double, kOctaveSlots>, 4> period{};
  alignas(64) std::array<std::array<double, kOctaveSlots>, 4> inv_period{};
};

/// One fractal sum of one basis (the main noise or one warp component).
struct FractalPlan {
  Basis basis = Basis::gradient;
  int dimensions = 3;
  Fractal kind = Fractal::fbm;
  CellDistance distance = CellDistance::euclidean;
  CellFeature feature = CellFeature::f1;
  float jitter = 1.0f;
  float ridge_offset = 1.0f;
  bool periodic = false;
  /// Which axes wrap (the same for every octave: octave k's period is period * lacunarity^k).
  std::array<bool, 4> periodic_axis{false, false, false, false};
  /// Lacunarity is exactly 2, so octave k's lattice coordinate is exactly 2^k times octave 0's
  /// (frequencies double exactly): the batch kernels may derive each octave's lattice split
  /// from the previous one instead of splitting afresh.
  bool doubling = false;
  int octave_count = 0;
  /// 1 / (sum of amplitudes), 0 when there is no octave.
  float normalisation = 0.0f;
  /// Mean of one octave's term (basis, |basis| or ridge), which faded octaves fall back to.
  float term_mean = 0.0f;
  /// term_mean * sum of amplitudes: added before normalising.
  float mean_total = 0.0f;
  std::array<OctavePlan, kMaxOctaves> octaves{};
  OctaveColumns columns{};  ///< `octaves` as structure-of-arrays
};

/// Everything the kernels need for one NoiseSpec.
struct NoisePlan {
  FractalPlan main;
  bool warped = false;
  double warp_amplitude = 0.0;
  float warp_amplitude_f = 0.0f;
  std::array<FractalPlan, 4> warp{};  ///< one decorrelated fBm per axis
};

/// One fractal sum of `basis`; `stream` decorrelates the main noise (0) from warp components.
FractalPlan make_fractal_plan(const BasisParams& basis, Fractal kind, double frequency,
                              double octaves, double lacunarity, double gain, double ridge_offset,
                              std::uint64_t stream, const std::array<double, 4>& base_period);

/// Validates `spec` (throws std::invalid_argument) and flattens it.
NoisePlan make_plan(const NoiseSpec& spec);

}  // namespace texgen::procedural::detail
