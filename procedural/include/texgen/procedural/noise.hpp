#pragma once
/// \file
/// Noise bases, fractals and domain warps with analytic gradients, evaluated one point at a
/// time or in batches (SIMD with runtime dispatch). Results are bit-identical whatever the
/// SIMD level, thread count or batch split.
///
/// Coordinates are doubles: each octave splits `position * frequency` into a 64-bit lattice
/// index and a local fraction (exact subtraction in double), so values stay exact far from
/// the origin. Valid range |position * frequency| < 2^51 lattice cells; beyond it the index
/// wraps silently. Non-finite input gives NaN (gradient, simplex, value) or an unspecified
/// finite value (cellular), never undefined behaviour. 2D simplex is the one exception to
/// exactness: its skew factor is irrational, so it loses about |q| * 2^-52 cells.
///
/// Value ranges of one octave: gradient, simplex and value noise about [-1, 1] with mean 0;
/// cellular returns distances in cells of that octave (Euclidean F1 mean ~0.43 in 2D, ~0.52
/// in 3D). Fractal sums are normalised by the sum of octave amplitudes.
///
/// Hashing: each axis' 64-bit index X is reduced to key(X) = lo32(X) * P_low + hi32(X) *
/// P_high (mod 2^32); corner keys are XOR-combined, multiplied by an odd constant and the top
/// bits pick gradients / values. The 64-bit seed is mixed once into a 32-bit key per octave.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include <glm/vec4.hpp>

namespace texgen::procedural {

/// The lattice function summed by a fractal.
enum class Basis : std::uint8_t {
  gradient,  ///< Improved gradient noise (Perlin 2002): quintic fade, 12 edge gradients. 2D/3D/4D.
  simplex,   ///< Simplex gradient noise (Perlin 2001 / Gustavson). 2D/3D.
  value,     ///< Value noise: hashed lattice values, quintic interpolation. 2D/3D.
  cellular,  ///< Worley cellular noise: distance to the nearest feature points. 2D/3D.
};

/// Distance metric for cellular noise.
enum class CellDistance : std::uint8_t { euclidean, manhattan, chebyshev };

/// Which feature-distance combination cellular noise returns.
enum class CellFeature : std::uint8_t { f1, f2, f2_minus_f1 };

/// How octaves are combined.
enum class Fractal : std::uint8_t {
  none,        ///< one octave of the basis, no normalisation
  fbm,         ///< sum of amp_i * basis(f_i p), normalised by the sum of amplitudes
  turbulence,  ///< sum of amp_i * |basis(f_i p)|, normalised
  ridged,      ///< Musgrave ridged multifractal: sum of amp_i * (offset - |basis|)^2, normalised
};

/// Parameters of the basis function. Cellular: F1/F2 come from the 3^D neighbouring cells
/// (exact for F1 with jitter <= 1 in all but rare configurations, as is standard).
struct BasisParams {
  Basis kind = Basis::gradient;  ///< default: improved gradient noise
  int dimensions = 3;            ///< 2, 3 or 4 (4 only for gradient); default 3
  std::uint64_t seed = 0;        ///< any 64-bit value; default 0
  /// Integer period per axis, in lattice cells of the first octave (0 = aperiodic).
  /// The lattice index is wrapped before hashing, so the result is exactly periodic with
  /// period `period[i] / frequency` in position units. Range 0..2^30. Default aperiodic.
  /// Octave k wraps with period[i] * lacunarity^k (lacunarity must then be an integer).
  /// Simplex cannot be periodic (validate() rejects it). Axes beyond `dimensions` must be 0.
  std::array<std::int32_t, 4> period{0, 0, 0, 0};
  CellDistance distance = CellDistance::euclidean;  ///< cellular only
  CellFeature feature = CellFeature::f1;            ///< cellular only
  float jitter = 1.0f;  ///< cellular only: feature-point jitter in cells, 0..1, default 1
};

/// Parameters of the fractal sum.
struct FractalParams {
  Fractal kind = Fractal::fbm;  ///< default fBm
  double frequency = 1.0;       ///< first-octave frequency, lattice cells per position unit; > 0
  double octaves = 4.0;         ///< 0..24, fractional: the last octave is weighted by the fraction
  double lacunarity = 2.0;    ///< frequency ratio between octaves, (1, 16] (integer when periodic)
  double gain = 0.5;          ///< amplitude ratio between octaves, 0..1
  double ridge_offset = 1.0;  ///< ridged only: offset subtracted from |basis|, 0..2, default 1
};

/// Domain warp: position p is replaced by p + amplitude * W(p), where W is a vector of
/// decorrelated fBm noises with the same basis, lacunarity, gain and periods. Disabled when
/// amplitude is 0. Periodic noise needs period[i] * warp.frequency / fractal.frequency to be
/// an integer on every periodic axis (validate() checks it), so the warp tiles too. The
/// gradient is the chain rule through the warp: (I + amplitude J_W)^T grad f(p').
struct WarpParams {
  double amplitude = 0.0;  ///< in position units, >= 0; default 0 (off)
  double frequency = 1.0;  ///< first-octave frequency of W, > 0 (periodic: must divide evenly)
  double octaves = 2.0;    ///< 0..24 (fractional)
};

/// Everything that defines a noise function.
struct NoiseSpec {
  BasisParams basis;
  FractalParams fractal;
  WarpParams warp;
};

/// A value and its analytic gradient with respect to position (units: value per position
/// unit). Unused gradient components (beyond `dimensions`) are 0.
struct NoiseSample {
  float value = 0.0f;
  glm::vec4 gradient{0.0f};
};

/// Structure-of-arrays input. `x`..`w` hold `count` coordinates each; axes beyond the spec's
/// dimensions may be null. `footprint` (filter width in position units, >= 0) may be null:
/// then every point is point-sampled (all octaves), bit-identical to a footprint of 0.
///
/// Band limiting: the octave of frequency f (lattice cells per unit) gets weight 1 for
/// f * w <= 1/4, 0 for f * w >= 2 and smoothstep in between (a lattice noise keeps most of
/// its energy below its lattice frequency, so this tracks a pixel-wide box filter better
/// than a cut at f * w = 1/2 does); the weight depends on w only, so gradients stay exact. A faded
/// octave falls back to the mean of its term (0 for fBm of zero-mean bases), and the sum keeps the
/// full normalisation, so detail fades to the mean instead of being rescaled. Octaves with weight 0
/// in a whole SIMD vector are not computed.
struct PointBatch {
  std::size_t count = 0;
  const double* x = nullptr;
  const double* y = nullptr;
  const double* z = nullptr;
  const double* w = nullptr;
  const float* footprint = nullptr;
};

/// Structure-of-arrays output: `value` receives `count` values. Each `gradient[i]` may be
/// null (not computed); when any is non-null the value+gradient kernel runs.
struct SampleBatch {
  float* value = nullptr;
  std::array<float*, 4> gradient{nullptr, nullptr, nullptr, nullptr};
};

/// Throws std::invalid_argument with a message naming the bad parameter and its valid range
/// (e.g. "noise parameter fractal.gain = 2 is out of range (must be in 0..1)").
void validate(const NoiseSpec& spec);

/// Evaluates the noise at every point of `points`. Band-limited: octaves whose frequency
/// exceeds the footprint's Nyquist limit fade out and are not computed. Thread-safe and
/// deterministic: any split of a batch gives the same bits. Validates `spec` first (throws
/// std::invalid_argument, also when a needed coordinate array is null).
void evaluate(const NoiseSpec& spec, const PointBatch& points, const SampleBatch& out);

/// Single-point API: the same function (same kernels) as the batch, bit for bit, value and
/// gradient together. `footprint` as PointBatch::footprint.
NoiseSample evaluate(const NoiseSpec& spec, const glm::dvec4& position, float footprint = 0.0f);

namespace detail {
struct NoisePlan;
}

/// A validated noise function, planned once (per-octave frequencies, amplitudes, hash keys)
/// and evaluated many times: the cheap way to call the single-point API in a loop.
/// Immutable and thread-safe; copies share the plan. Same bits as the free functions.
class Noise {
 public:
  /// Validates and plans `spec` (throws std::invalid_argument like validate()).
  explicit Noise(const NoiseSpec& spec);

  const NoiseSpec& spec() const noexcept { return spec_; }

  /// As the free batch evaluate(), without re-planning.
  void evaluate(const PointBatch& points, const SampleBatch& out) const;

  /// As the free single-point evaluate(), without re-planning.
  NoiseSample evaluate(const glm::dvec4& position, float footprint = 0.0f) const;

 private:
  NoiseSpec spec_;
  std::shared_ptr<const detail::NoisePlan> plan_;
};

/// The SIMD target the batch API dispatches to on this machine (e.g. "AVX3", "AVX2").
std::string active_simd_target();

}  // namespace texgen::procedural
