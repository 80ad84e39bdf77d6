// Simplex noise kernels for every Highway target, and their runtime dispatch.

#include "noise_targets.h"  // must precede hwy includes

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "noise_kernels_simplex.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

#include "noise_driver-inl.h"
#include "noise_kernels.h"
#include "noise_point-inl.h"
#include "noise_simplex-inl.h"

HWY_BEFORE_NAMESPACE();
namespace texgen::procedural::detail::HWY_NAMESPACE {

void SimplexBatch(const NoisePlan& plan, const PointBatch& points, const SampleBatch& out) {
  switch (plan.main.dimensions) {
    case 2:
      return RunBatch<SimplexBasis2>(plan, points, out);
    default:
      return RunBatch<SimplexBasis3>(plan, points, out);
  }
}

void SimplexPoint(const NoisePlan& plan, const double* position, float footprint,
                  NoiseSample* out) {
  switch (plan.main.dimensions) {
    case 2:
      return PointKernel<SimplexBasis2>(plan, position, footprint, out);
    default:
      return PointKernel<SimplexBasis3>(plan, position, footprint, out);
  }
}

}  // namespace texgen::procedural::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace texgen::procedural::detail {

HWY_EXPORT(SimplexBatch);
HWY_EXPORT(SimplexPoint);

void simplex_batch(const NoisePlan& plan, const PointBatch& points, const SampleBatch& out) {
  HWY_DYNAMIC_DISPATCH(SimplexBatch)(plan, points, out);
}

void simplex_point(const NoisePlan& plan, const double* position, float footprint,
                   NoiseSample* out) {
  HWY_DYNAMIC_DISPATCH(SimplexPoint)(plan, position, footprint, out);
}

}  // namespace texgen::procedural::detail
#endif  // HWY_ONCE
