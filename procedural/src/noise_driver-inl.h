// Internal: the batch driver around EvaluateNoise: blocks of N lanes and padded tails.
// Per-target header.

#if defined(TEXGEN_NOISE_DRIVER_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TEXGEN_NOISE_DRIVER_INL_H_
#undef TEXGEN_NOISE_DRIVER_INL_H_
#else
#define TEXGEN_NOISE_DRIVER_INL_H_
#endif

#include <algorithm>
#include <cstring>

#include "hwy/cache_control.h"
#include "noise_fractal-inl.h"
#include "noise_plan.h"
#include "noise_simd-inl.h"

HWY_BEFORE_NAMESPACE();
namespace texgen::procedural::detail::HWY_NAMESPACE {

/// The largest vector any target uses, in float lanes.
inline constexpr std::size_t kMaxLanes = 64;
/// Points ahead of the current block whose positions LoadBlock prefetches.
inline constexpr std::size_t kPrefetchAhead = 64;

/// Loads N lanes of positions from the batch starting at `first`; past the end of the batch
/// the last point is repeated (so padding never forces extra octaves).
template <class DF>
HWY_INLINE void LoadBlock(DF df, const PointBatch& points, int dims, std::size_t first,
                          Positions<DF>& p, VF<DF>& footprint) {
  const DD<DF> dd;
  const std::size_t n = hn::Lanes(df);
  const std::size_t half = n / 2;
  const double* axes[4] = {points.x, points.y, points.z, points.w};
  if (first + n <= points.count) {
    for (int a = 0; a < dims; ++a) {
      p.lo[a] = hn::LoadU(dd, axes[a] + first);
      p.hi[a] = hn::LoadU(dd, axes[a] + first + half);
      // A block takes hundreds of cycles: fetching a few blocks ahead hides the memory latency
      // that sequential prefetching alone left in (measured on 24 MB of points).
      if (first + kPrefetchAhead < points.count) hwy::Prefetch(axes[a] + first + kPrefetchAhead);
    }
    footprint = points.footprint ? hn::LoadU(df, points.footprint + first) : hn::Zero(df);
    return;
  }
  alignas(64) double buffer[kMaxLanes];
  alignas(64) float fbuffer[kMaxLanes];
  const std::size_t valid = points.count - first;
  for (int a = 0; a < dims; ++a) {
    std::copy_n(axes[a] + first, valid, buffer);
    std::fill(buffer + valid, buffer + n, axes[a][points.count - 1]);
    p.lo[a] = hn::Load(dd, buffer);
    p.hi[a] = hn::LoadU(dd, buffer + half);
  }
  if (points.footprint) {
    std::copy_n(points.footprint + first, valid, fbuffer);
    std::fill(fbuffer + valid, fbuffer + n, points.footprint[points.count - 1]);
    footprint = hn::Load(df, fbuffer);
  } else {
    footprint = hn::Zero(df);
  }
}

/// Stores `count` (<= N) lanes of v at dst.
template <class DF>
HWY_INLINE void StoreLanes(DF df, VF<DF> v, float* dst, std::size_t count) {
  if (count == hn::Lanes(df)) {
    hn::StoreU(v, df, dst);
    return;
  }
  alignas(64) float buffer[kMaxLanes];
  hn::Store(v, df, buffer);
  std::copy_n(buffer, count, dst);
}

/// kPlain: no footprint and no periodic axis (see FractalSum).
template <class Basis, bool kGrad, bool kPlain>
void BatchLoop(const NoisePlan& plan, const PointBatch& points, const SampleBatch& out) {
  constexpr int kDims = Basis::kDimensions;
  using DF = hn::ScalableTag<float>;
  const DF df;
  const std::size_t n = hn::Lanes(df);
  const bool band_limited = points.footprint != nullptr;
  NoiseMemory<Basis> memory;
  for (std::size_t first = 0; first < points.count; first += n) {
    Positions<DF> p;
    VF<DF> footprint;
    LoadBlock(df, points, kDims, first, p, footprint);
    VF<DF> value;
    VF<DF> grad[kDims];
    EvaluateNoise<Basis, kGrad, kPlain>(df, plan, p, footprint, band_limited, memory, value, grad);
    const std::size_t count = std::min(n, points.count - first);
    if (out.value) StoreLanes(df, value, out.value + first, count);
    if constexpr (kGrad) {
      for (int a = 0; a < kDims; ++a) {
        float* dst = out.gradient[static_cast<std::size_t>(a)];
        if (dst) StoreLanes(df, grad[a], dst + first, count);
      }
    }
  }
  // Gradient components beyond the dimensions are 0.
  if constexpr (kGrad) {
    for (int a = kDims; a < 4; ++a) {
      float* dst = out.gradient[static_cast<std::size_t>(a)];
      if (dst) std::fill(dst, dst + points.count, 0.0f);
    }
  }
}

/// Whether any fractal sum of the plan wraps.
inline bool AnyPeriodic(const NoisePlan& plan) {
  bool periodic = plan.main.periodic;
  if (plan.warped) {
    for (const FractalPlan& w : plan.warp) periodic = periodic || w.periodic;
  }
  return periodic;
}

/// Runs the value or value+gradient batch loop, whichever `out` asks for.
template <class Basis>
HWY_INLINE void RunBatch(const NoisePlan& plan, const PointBatch& points, const SampleBatch& out) {
  const bool gradient = std::any_of(out.gradient.begin(), out.gradient.end(),
                                    [](const float* g) { return g != nullptr; });
  const bool plain = points.footprint == nullptr && !AnyPeriodic(plan);
  if (gradient) {
    return plain ? BatchLoop<Basis, true, true>(plan, points, out)
                 : BatchLoop<Basis, true, false>(plan, points, out);
  }
  return plain ? BatchLoop<Basis, false, true>(plan, points, out)
               : BatchLoop<Basis, false, false>(plan, points, out);
}

}  // namespace texgen::procedural::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // include guard toggle
