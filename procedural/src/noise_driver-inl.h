// Internal: the batch and single-point drivers around EvaluateNoise: blocks of N lanes, padded
// tails, and the 4-lane single point. Per-target header.

#if defined(TEXGEN_NOISE_DRIVER_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TEXGEN_NOISE_DRIVER_INL_H_
#undef TEXGEN_NOISE_DRIVER_INL_H_
#else
#define TEXGEN_NOISE_DRIVER_INL_H_
#endif

#include <algorithm>
#include <cstring>

#include "noise_fractal-inl.h"
#include "noise_plan.h"
#include "noise_simd-inl.h"

HWY_BEFORE_NAMESPACE();
namespace texgen::procedural::detail::HWY_NAMESPACE {

/// The largest vector any target uses, in float lanes.
inline constexpr std::size_t kMaxLanes = 64;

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

template <class Basis, bool kGrad>
void BatchLoop(const NoisePlan& plan, const PointBatch& points, const SampleBatch& out) {
  constexpr int kDims = Basis::kDimensions;
  using DF = hn::ScalableTag<float>;
  const DF df;
  const std::size_t n = hn::Lanes(df);
  const bool band_limited = points.footprint != nullptr;
  for (std::size_t first = 0; first < points.count; first += n) {
    Positions<DF> p;
    VF<DF> footprint;
    LoadBlock(df, points, kDims, first, p, footprint);
    VF<DF> value;
    VF<DF> grad[kDims];
    EvaluateNoise<Basis, kGrad>(df, plan, p, footprint, band_limited, value, grad);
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

template <class Basis, bool kGrad>
void PointKernel(const NoisePlan& plan, const double* position, float footprint, NoiseSample* out) {
  constexpr int kDims = Basis::kDimensions;
  using DF = hn::CappedTag<float, 4>;
  const DF df;
  const DD<DF> dd;
  Positions<DF> p;
  for (int a = 0; a < kDims; ++a) {
    p.lo[a] = hn::Set(dd, position[a]);
    p.hi[a] = p.lo[a];
  }
  VF<DF> value;
  VF<DF> grad[kDims];
  // A non-zero footprint takes the band-limited path; footprint 0 gives the same bits either
  // way (every weight is exactly 1), so the batch API with a null footprint agrees too.
  EvaluateNoise<Basis, kGrad>(df, plan, p, hn::Set(df, footprint), footprint != 0.0f, value, grad);
  out->value = hn::GetLane(value);
  out->gradient = glm::vec4(0.0f);
  if constexpr (kGrad) {
    for (int a = 0; a < kDims; ++a) out->gradient[a] = hn::GetLane(grad[a]);
  }
}

/// Runs the value or value+gradient batch loop, whichever `out` asks for.
template <class Basis>
HWY_INLINE void RunBatch(const NoisePlan& plan, const PointBatch& points, const SampleBatch& out) {
  const bool gradient = std::any_of(out.gradient.begin(), out.gradient.end(),
                                    [](const float* g) { return g != nullptr; });
  if (gradient) {
    BatchLoop<Basis, true>(plan, points, out);
  } else {
    BatchLoop<Basis, false>(plan, points, out);
  }
}

}  // namespace texgen::procedural::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // include guard toggle
