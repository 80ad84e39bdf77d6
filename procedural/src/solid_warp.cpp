// GradientWarp: three decorrelated gradient fBms displacing the lookup position.

#include "solid_warp.h"

#include "solid_noise_params.h"
#include "solid_seed.h"
#include "solid_tiling.h"

namespace texgen::procedural::solid_impl {

glm::vec3 WarpJacobian::pull_back(std::size_t i, const glm::vec3& g) const {
  glm::dvec3 result(g);
  for (int r = 0; r < 3; ++r) {
    result += amplitude * static_cast<double>(g[r]) *
              glm::dvec3(component[static_cast<std::size_t>(r)].gradient(i));
  }
  return glm::vec3(result);
}

GradientWarp::GradientWarp(ParameterReader& parameters, std::uint64_t seed, double tile_period)
    : amplitude_(parameters.number("warp_amplitude")) {
  const double frequency = frequency_for_period(parameters.number("warp_frequency"), tile_period);
  parameters.adjust("warp_frequency", frequency);
  for (std::size_t r = 0; r < 3; ++r) {
    NoiseSpec spec;
    spec.basis.kind = Basis::gradient;
    spec.basis.dimensions = 3;
    spec.basis.seed = derive_seed(seed, 100 + r);
    if (tile_period > 0.0) {
      const std::int32_t cells = cycles_per_period(frequency, tile_period);
      spec.basis.period = {cells, cells, 0, 0};
    }
    spec.fractal.kind = Fractal::fbm;
    spec.fractal.frequency = frequency;
    spec.fractal.octaves = parameters.number("warp_octaves");
    validate_noise(parameters, spec);
    components_.emplace_back(spec);
  }
}

void GradientWarp::apply(PointChunk& points, WarpJacobian& jacobian) const {
  jacobian.amplitude = amplitude_;
  if (!active()) return;
  for (std::size_t r = 0; r < 3; ++r) evaluate_noise(components_[r], points, jacobian.component[r]);
  for (std::size_t i = 0; i < points.count; ++i) {
    points.x[i] += amplitude_ * static_cast<double>(jacobian.component[0].value[i]);
    points.y[i] += amplitude_ * static_cast<double>(jacobian.component[1].value[i]);
    points.z[i] += amplitude_ * static_cast<double>(jacobian.component[2].value[i]);
  }
}

}  // namespace texgen::procedural::solid_impl
