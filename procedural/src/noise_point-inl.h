// Internal: the single-point kernel. It evaluates octave first + k of the one point in lane k,
// so a 4-octave fBm costs one pass of the vector kernel instead of four, then adds the lanes
// in octave order: per octave the same operations on the same numbers as the batch, and the
// same sequence of additions, so the same bits. Per-target header.

#if defined(TEXGEN_NOISE_POINT_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TEXGEN_NOISE_POINT_INL_H_
#undef TEXGEN_NOISE_POINT_INL_H_
#else
#define TEXGEN_NOISE_POINT_INL_H_
#endif

#include <algorithm>

#include "noise_fractal-inl.h"
#include "noise_octaves-inl.h"
#include "noise_plan.h"
#include "noise_simd-inl.h"

HWY_BEFORE_NAMESPACE();
namespace texgen::procedural::detail::HWY_NAMESPACE {

/// Octaves per pass of the single-point kernel (fewer on narrower targets).
inline constexpr std::size_t kPointLanes = 8;

/// One fractal sum of Basis at the single position p, as FractalSum computes it for a lane of
/// the batch. `band_limited` as FractalSum's (a footprint of 0 gives the same bits either way).
template <class Basis, bool kGrad>
HWY_INLINE void FractalSumOfPoint(const FractalPlan& plan, const double* p, float footprint,
                                  bool band_limited, float& value, float* grad) {
  constexpr int kDims = Basis::kDimensions;
  using DF = hn::CappedTag<float, kPointLanes>;
  const DF df;
  const DD<DF> dd;
  const int lanes = static_cast<int>(hn::Lanes(df));
  const std::size_t half = hn::Lanes(df) / 2;  // 0 on SCALAR, whose halves are one lane
  const OctaveColumns& columns = plan.columns;

  float sum = 0.0f;
  float gsum[kDims];
  for (int a = 0; a < kDims; ++a) gsum[a] = 0.0f;
  alignas(64) float contribution[kPointLanes];
  alignas(64) float weight[kPointLanes];
  alignas(64) float gradient_term[kDims][kPointLanes];

  for (int first = 0; first < plan.octave_count; first += lanes) {
    const auto slot = static_cast<std::size_t>(first);
    auto amplitude = hn::LoadU(df, columns.amplitude.data() + slot);
    const auto frequency_f = hn::LoadU(df, columns.frequency_f.data() + slot);
    auto band_weight = hn::Set(df, 1.0f);
    if (band_limited) {
      band_weight = BandWeight(df, hn::Mul(hn::Set(df, footprint), frequency_f));
      amplitude = hn::Mul(amplitude, band_weight);
    }
    Positions<DF> q;
    const auto frequency_lo = hn::LoadU(dd, columns.frequency.data() + slot);
    const auto frequency_hi = hn::LoadU(dd, columns.frequency.data() + slot + half);
    for (int a = 0; a < kDims; ++a) {
      const auto position = hn::Set(dd, p[a]);
      q.lo[a] = hn::Mul(position, frequency_lo);
      q.hi[a] = hn::Mul(position, frequency_hi);
    }
    VF<DF> n = hn::Zero(df);
    VF<DF> dn[kDims];
    Basis::template Eval<kGrad, true>(df, plan, LoadOctaves(df, plan, first), q, n, dn);

    VF<DF> dscale;
    hn::Store(hn::Mul(amplitude, OctaveTerm(df, plan, n, dscale)), df, contribution);
    hn::Store(band_weight, df, weight);
    if constexpr (kGrad) {
      const auto factor = hn::Mul(hn::Mul(amplitude, frequency_f), dscale);
      for (int a = 0; a < kDims; ++a) hn::Store(hn::Mul(factor, dn[a]), df, gradient_term[a]);
    }
    // The batch's accumulation, octave by octave; faded-out octaves (weight 0) add nothing.
    const int count = std::min(lanes, plan.octave_count - first);
    for (int k = 0; k < count; ++k) {
      if (band_limited && !(weight[k] > 0.0f)) continue;
      sum = sum + contribution[k];
      if constexpr (kGrad) {
        for (int a = 0; a < kDims; ++a) gsum[a] = gsum[a] + gradient_term[a][k];
      }
    }
  }
  value = (sum + plan.mean_total) * plan.normalisation;
  if constexpr (kGrad) {
    for (int a = 0; a < kDims; ++a) grad[a] = gsum[a] * plan.normalisation;
  }
}

/// EvaluateNoise for one point: optional domain warp, then the fractal sum.
template <class Basis>
HWY_INLINE void EvaluatePoint(const NoisePlan& plan, const double* p, float footprint,
                              bool band_limited, float& value, float* grad) {
  constexpr int kDims = Basis::kDimensions;
  if (!plan.warped) {
    FractalSumOfPoint<Basis, true>(plan.main, p, footprint, band_limited, value, grad);
    return;
  }
  float jacobian[kDims][kDims];
  double warped[4] = {p[0], p[1], p[2], p[3]};
  for (int i = 0; i < kDims; ++i) {
    float w;
    FractalSumOfPoint<Basis, true>(plan.warp[static_cast<std::size_t>(i)], p, footprint,
                                   band_limited, w, jacobian[i]);
    warped[i] = p[i] + plan.warp_amplitude * static_cast<double>(w);
  }
  float g[kDims];
  FractalSumOfPoint<Basis, true>(plan.main, warped, footprint, band_limited, value, g);
  for (int j = 0; j < kDims; ++j) {
    float chain = g[0] * jacobian[0][j];
    for (int i = 1; i < kDims; ++i) chain = chain + g[i] * jacobian[i][j];
    grad[j] = g[j] + plan.warp_amplitude_f * chain;
  }
}

/// Value and gradient at one point (the single-point API).
template <class Basis>
void PointKernel(const NoisePlan& plan, const double* position, float footprint, NoiseSample* out) {
  constexpr int kDims = Basis::kDimensions;
  float grad[kDims];
  // A non-zero footprint takes the band-limited path; footprint 0 gives the same bits either
  // way (every weight is exactly 1), so the batch API with a null footprint agrees too.
  EvaluatePoint<Basis>(plan, position, footprint, footprint != 0.0f, out->value, grad);
  out->gradient = glm::vec4(0.0f);
  for (int a = 0; a < kDims; ++a) out->gradient[a] = grad[a];
}

}  // namespace texgen::procedural::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // include guard toggle
