// The public noise API: validates and plans a NoiseSpec, then calls the basis family's
// runtime-dispatched kernels.

#include "noise_targets.h"  // must precede hwy includes

#include <memory>
#include <stdexcept>
#include <string>

#include "hwy/targets.h"
#include "noise_kernels.h"
#include "noise_plan.h"
#include "texgen/procedural/noise.hpp"

namespace texgen::procedural {
namespace {

detail::BatchKernel batch_kernel(Basis basis) {
  switch (basis) {
    case Basis::gradient:
      return detail::gradient_batch;
    case Basis::simplex:
      return detail::simplex_batch;
    case Basis::value:
      return detail::value_batch;
    case Basis::cellular:
      return detail::cellular_batch;
  }
  return detail::gradient_batch;
}

detail::PointKernelFn point_kernel(Basis basis) {
  switch (basis) {
    case Basis::gradient:
      return detail::gradient_point;
    case Basis::simplex:
      return detail::simplex_point;
    case Basis::value:
      return detail::value_point;
    case Basis::cellular:
      return detail::cellular_point;
  }
  return detail::gradient_point;
}

}  // namespace

Noise::Noise(const NoiseSpec& spec)
    : spec_(spec), plan_(std::make_shared<const detail::NoisePlan>(detail::make_plan(spec))) {}

void Noise::evaluate(const PointBatch& points, const SampleBatch& out) const {
  if (points.count == 0) return;
  const double* axes[4] = {points.x, points.y, points.z, points.w};
  for (int a = 0; a < spec_.basis.dimensions; ++a) {
    if (!axes[a]) {
      throw std::invalid_argument("noise batch: coordinate array " + std::string(1, "xyzw"[a]) +
                                  " is null (the noise has " +
                                  std::to_string(spec_.basis.dimensions) + " dimensions)");
    }
  }
  batch_kernel(spec_.basis.kind)(*plan_, points, out);
}

NoiseSample Noise::evaluate(const glm::dvec4& position, float footprint) const {
  const double coordinates[4] = {position.x, position.y, position.z, position.w};
  NoiseSample sample;
  point_kernel(spec_.basis.kind)(*plan_, coordinates, footprint, &sample);
  return sample;
}

void evaluate(const NoiseSpec& spec, const PointBatch& points, const SampleBatch& out) {
  Noise(spec).evaluate(points, out);
}

NoiseSample evaluate(const NoiseSpec& spec, const glm::dvec4& position, float footprint) {
  return Noise(spec).evaluate(position, footprint);
}

std::string active_simd_target() {
  // The choice HWY_DYNAMIC_DISPATCH makes: the best supported target that was compiled.
  const std::int64_t usable = hwy::SupportedTargets() & HWY_TARGETS;
  return hwy::TargetName(usable & -usable);
}

}  // namespace texgen::procedural
