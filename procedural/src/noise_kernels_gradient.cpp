// Gradient noise kernels for every Highway target, and their runtime dispatch.

#include "noise_targets.h"  // must precede hwy includes

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "noise_kernels_gradient.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

#include "noise_driver-inl.h"
#include "noise_gradient-inl.h"
#include "noise_kernels.h"
#include "noise_point-inl.h"

HWY_BEFORE_NAMESPACE();
namespace texgen::procedural::detail::HWY_NAMESPACE {

void GradientBatch(const NoisePlan& plan, const PointBatch& points, const SampleBatch& out) {
  switch (plan.main.dimensions) {
    case 2:
      return RunBatch<GradientBasis<2>>(plan, points, out);
    case 3:
      return RunBatch<GradientBasis<3>>(plan, points, out);
    default:
      return RunBatch<GradientBasis<4>>(plan, points, out);
  }
}

void GradientPoint(const NoisePlan& plan, const double* position, float footprint,
                   NoiseSample* out) {
  switch (plan.main.dimensions) {
    case 2:
      return PointKernel<GradientBasis<2>>(plan, position, footprint, out);
    case 3:
      return PointKernel<GradientBasis<3>>(plan, position, footprint, out);
    default:
      return PointKernel<GradientBasis<4>>(plan, position, footprint, out);
  }
}

}  // namespace texgen::procedural::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace texgen::procedural::detail {

HWY_EXPORT(GradientBatch);
HWY_EXPORT(GradientPoint);

void gradient_batch(const NoisePlan& plan, const PointBatch& points, const SampleBatch& out) {
  HWY_DYNAMIC_DISPATCH(GradientBatch)(plan, points, out);
}

void gradient_point(const NoisePlan& plan, const double* position, float footprint,
                    NoiseSample* out) {
  HWY_DYNAMIC_DISPATCH(GradientPoint)(plan, position, footprint, out);
}

}  // namespace texgen::procedural::detail
#endif  // HWY_ONCE
