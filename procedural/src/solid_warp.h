#pragma once
// A domain warp by gradient-noise fBm with its Jacobian, for noises whose own warp would
// use an unsuitable basis (the noise API warps cellular noise with cellular fBm).

#include <array>
#include <cstdint>
#include <vector>

#include "solid_field.h"
#include "solid_parameters.h"
#include "texgen/procedural/noise.hpp"

namespace texgen::procedural::solid_impl {

/// Derivatives of the warp at a chunk's points: component[r].gradient(i) = ∇W_r(p_i).
struct WarpJacobian {
  std::array<NoiseChunk, 3> component;
  double amplitude = 0.0;

  /// ∇_p f(p + a W(p)) from ∇f at the warped point: (I + a J_W)^T g.
  glm::vec3 pull_back(std::size_t i, const glm::vec3& g) const;
};

/// p -> p + amplitude * (W_x, W_y, W_z)(p), each W_r an independent gradient fBm.
class GradientWarp {
 public:
  /// Reads warp_amplitude, warp_frequency (rounded for tiling, recorded) and warp_octaves;
  /// lacunarity 2, gain 1/2, seeds derived from `seed`.
  GradientWarp(ParameterReader& parameters, std::uint64_t seed, double tile_period);

  bool active() const noexcept { return amplitude_ > 0.0; }

  /// Moves `points` to their warped positions (footprints unchanged) and fills `jacobian`.
  void apply(PointChunk& points, WarpJacobian& jacobian) const;

 private:
  std::vector<Noise> components_;  ///< W_x, W_y, W_z, planned once
  double amplitude_ = 0.0;
};

}  // namespace texgen::procedural::solid_impl
