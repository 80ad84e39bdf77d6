// Cellular noise kernels for every Highway target, and their runtime dispatch.

#include "noise_targets.h"  // must precede hwy includes

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "noise_kernels_cellular.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

#include "noise_cellular-inl.h"
#include "noise_driver-inl.h"
#include "noise_kernels.h"
#include "noise_point-inl.h"

HWY_BEFORE_NAMESPACE();
namespace texgen::procedural::detail::HWY_NAMESPACE {

void CellularBatch(const NoisePlan& plan, const PointBatch& points, const SampleBatch& out) {
  switch (plan.main.dimensions) {
    case 2:
      return RunBatch<CellularBasis<2>>(plan, points, out);
    default:
      return RunBatch<CellularBasis<3>>(plan, points, out);
  }
}

void CellularPoint(const NoisePlan& plan, const double* position, float footprint,
                   NoiseSample* out) {
  switch (plan.main.dimensions) {
    case 2:
      return PointKernel<CellularBasis<2>>(plan, position, footprint, out);
    default:
      return PointKernel<CellularBasis<3>>(plan, position, footprint, out);
  }
}

}  // namespace texgen::procedural::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace texgen::procedural::detail {

HWY_EXPORT(CellularBatch);
HWY_EXPORT(CellularPoint);

void cellular_batch(const NoisePlan& plan, const PointBatch& points, const SampleBatch& out) {
  HWY_DYNAMIC_DISPATCH(CellularBatch)(plan, points, out);
}

void cellular_point(const NoisePlan& plan, const double* position, float footprint,
                    NoiseSample* out) {
  HWY_DYNAMIC_DISPATCH(CellularPoint)(plan, position, footprint, out);
}

}  // namespace texgen::procedural::detail
#endif  // HWY_ONCE
