// Value noise kernels for every Highway target, and their runtime dispatch.

#include "noise_targets.h"  // must precede hwy includes

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "noise_kernels_value.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

#include "noise_driver-inl.h"
#include "noise_kernels.h"
#include "noise_point-inl.h"
#include "noise_value-inl.h"

HWY_BEFORE_NAMESPACE();
namespace texgen::procedural::detail::HWY_NAMESPACE {

void ValueBatch(const NoisePlan& plan, const PointBatch& points, const SampleBatch& out) {
  switch (plan.main.dimensions) {
    case 2:
      return RunBatch<ValueBasis<2>>(plan, points, out);
    default:
      return RunBatch<ValueBasis<3>>(plan, points, out);
  }
}

void ValuePoint(const NoisePlan& plan, const double* position, float footprint, NoiseSample* out) {
  switch (plan.main.dimensions) {
    case 2:
      return PointKernel<ValueBasis<2>>(plan, position, footprint, out);
    default:
      return PointKernel<ValueBasis<3>>(plan, position, footprint, out);
  }
}

}  // namespace texgen::procedural::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace texgen::procedural::detail {

HWY_EXPORT(ValueBatch);
HWY_EXPORT(ValuePoint);

void value_batch(const NoisePlan& plan, const PointBatch& points, const SampleBatch& out) {
  HWY_DYNAMIC_DISPATCH(ValueBatch)(plan, points, out);
}

void value_point(const NoisePlan& plan, const double* position, float footprint, NoiseSample* out) {
  HWY_DYNAMIC_DISPATCH(ValuePoint)(plan, position, footprint, out);
}

}  // namespace texgen::procedural::detail
#endif  // HWY_ONCE
