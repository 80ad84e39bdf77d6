#pragma once
/// \file
/// Noise bases, fractals and domain warps with analytic gradients, evaluated one point at a
/// time or in batches (SIMD with runtime dispatch). Results are bit-identical whatever the
/// SIMD level, thread count or batch split.
///
/// Coordinates are doubles: each evaluation splits `position * frequency` into a 64-bit
/// lattice index and a local fraction, so values stay exact far from the origin
/// (|position * frequency| < 2^51).

#include <array>
#include <cstddef>
#include <cstdint>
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

/// Parameters of the basis function.
struct BasisParams {
  Basis kind = Basis::gradient;  ///< default: improved gradient noise
  int dimensions = 3;            ///< 2, 3 or 4 (4 only for gradient); default 3
  std::uint64_t seed = 0;        ///< any 64-bit value; default 0
  /// Integer period per axis, in lattice cells of the first octave (0 = aperiodic).
  /// The lattice index is wrapped before hashing, so the result is exactly periodic with
  /// period `period[i] / frequency` in position units. Range 0..2^30. Default aperiodic.
  std::array<std::int32_t, 4> period{0, 0, 0, 0};
  CellDistance distance = CellDistance::euclidean;  ///< cellular only
  CellFeature feature = CellFeature::f1;            ///< cellular only
  float jitter = 1.0f;  ///< cellular only: feature-point jitter in cells, 0..1, default 1
};

/// Parameters of the fractal sum.
struct FractalParams {
  Fractal kind = Fractal::fbm;  ///< default fBm
  double frequency = 1.0;       ///< first-octave frequency, cycles per position unit; > 0
  double octaves = 4.0;  ///< 0..24, fractional: the last octave is weighted by the fraction
  double lacunarity = 2.0;  ///< frequency ratio between octaves, > 1 (integer when periodic)
  double gain = 0.5;        ///< amplitude ratio between octaves, 0..1
  double ridge_offset = 1.0;  ///< ridged only: offset subtracted from |basis|, default 1
};

/// Domain warp: position p is replaced by p + amplitude * W(p), where W is a vector of
/// decorrelated fBm noises with the same basis and periods. Disabled when amplitude is 0.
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
/// then every point is point-sampled (all octaves).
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

/// Throws std::invalid_argument with a message naming the bad parameter and its valid range.
void validate(const NoiseSpec& spec);

/// Evaluates the noise at every point of `points`. Band-limited: octaves whose frequency
/// exceeds the footprint's Nyquist limit fade out and are not computed. Thread-safe.
void evaluate(const NoiseSpec& spec, const PointBatch& points, const SampleBatch& out);

/// Single-point API: the same function as the batch, bit for bit.
NoiseSample evaluate(const NoiseSpec& spec, const glm::dvec4& position, float footprint = 0.0f);

/// The SIMD target the batch API dispatches to on this machine (e.g. "AVX3", "AVX2").
std::string active_simd_target();

}  // namespace texgen::procedural
