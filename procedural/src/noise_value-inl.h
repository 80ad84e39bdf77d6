// Internal: value noise in 2D and 3D (hashed lattice values in [-1, 1), quintic blend).
// Per-target header.

#if defined(TEXGEN_NOISE_VALUE_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TEXGEN_NOISE_VALUE_INL_H_
#undef TEXGEN_NOISE_VALUE_INL_H_
#else
#define TEXGEN_NOISE_VALUE_INL_H_
#endif

#include "noise_gradient-inl.h"
#include "noise_interp-inl.h"
#include "noise_lattice-inl.h"
#include "noise_simd-inl.h"

HWY_BEFORE_NAMESPACE();
namespace texgen::procedural::detail::HWY_NAMESPACE {

/// Lattice value in [-1, 1) from the top 24 bits of a corner hash (exact conversion).
template <class DF>
HWY_INLINE VF<DF> HashToUnit(DF df, VU<DF> hash) {
  const DI<DF> di;
  const auto top = hn::ShiftRight<8>(hn::BitCast(di, hash));  // arithmetic: [-2^23, 2^23)
  return hn::Mul(hn::ConvertTo(df, top), hn::Set(df, 1.0f / 8388608.0f));
}

/// Value noise, kDims = 2 or 3. Value in [-1, 1).
template <int kDims>
struct ValueBasis {
  static constexpr int kDimensions = kDims;

  template <bool kGrad, bool kPeriodic, class DF>
  static HWY_INLINE void Eval(DF df, const FractalPlan& plan, const OctaveLanes<DF>& octave,
                              const Positions<DF>& q, VF<DF>& value, VF<DF>* grad) {
    constexpr int kCorners = 1 << kDims;
    VF<DF> t[kDims];
    VU<DF> keys[kCorners];
    LatticeCorners<kDims, kPeriodic>(df, plan, octave, q, t, keys);
    VF<DF> fade[kDims];
    TEXGEN_NOISE_UNROLL
    for (int a = 0; a < kDims; ++a) fade[a] = Fade(df, t[a], hn::Sub(t[a], hn::Set(df, 1.0f)));
    VF<DF> corner[kCorners];
    TEXGEN_NOISE_UNROLL
    for (int c = 0; c < kCorners; ++c) corner[c] = HashToUnit(df, MixCorner(df, keys[c]));
    if constexpr (!kGrad) {
      value = Multilinear<kDims>(corner, fade);
    } else {
      VF<DF> dfade[kDims];
      value = MultilinearWithDerivatives<kDims>(corner, fade, dfade);
      TEXGEN_NOISE_UNROLL
      for (int a = 0; a < kDims; ++a) grad[a] = hn::Mul(FadeDerivative(df, t[a]), dfade[a]);
    }
  }
};

}  // namespace texgen::procedural::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // include guard toggle
