// The public noise API: validates and plans a NoiseSpec, then calls the basis family's
// runtime-dispatched kernels.

#include "noise_targets.h"  // must precede hwy includes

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

void evaluate(const NoiseSpec& spec, const PointBatch& points, const SampleBatch& out) {
  const detail::NoisePlan plan = detail::make_plan(spec);
  if (points.count == 0) return;
  const double* axes[4] = {points.x, points.y, points.z, points.w};
  for (int a = 0; a < spec.basis.dimensions; ++a) {
    if (!axes[a]) {
      throw std::invalid_argument("noise batch: coordinate array " + std::string(1, "xyzw"[a]) +
                                  " is null (the noise has " +
                                  std::to_string(spec.basis.dimensions) + " dimensions)");
    }
  }
  batch_kernel(spec.basis.kind)(plan, points, out);
}

NoiseSample evaluate(const NoiseSpec& spec, const glm::dvec4& position, float footprint) {
  const detail::NoisePlan plan = detail::make_plan(spec);
  const double coordinates[4] = {position.x, position.y, position.z, position.w};
  NoiseSample sample;
  point_kernel(spec.basis.kind)(plan, coordinates, footprint, &sample);
  return sample;
}

std::string active_simd_target() {
  // The choice HWY_DYNAMIC_DISPATCH makes: the best supported target that was compiled.
  const std::int64_t usable = hwy::SupportedTargets() & HWY_TARGETS;
  return hwy::TargetName(usable & -usable);
}

}  // namespace texgen::procedural
