// Internal: vector types and small exact helpers shared by the noise kernels.
// Per-target header: included once per Highway target via foreach_target.h.

#if defined(TEXGEN_NOISE_SIMD_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TEXGEN_NOISE_SIMD_INL_H_
#undef TEXGEN_NOISE_SIMD_INL_H_
#else
#define TEXGEN_NOISE_SIMD_INL_H_
#endif

#include <type_traits>

#include "hwy/highway.h"

#ifndef TEXGEN_NOISE_UNROLL
/// Fully unrolls the small fixed loops over axes and corners, so their arrays of vectors
/// stay in registers.
#define TEXGEN_NOISE_UNROLL _Pragma("GCC unroll 16")
#endif

HWY_BEFORE_NAMESPACE();
namespace texgen::procedural::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// A float vector of N lanes (DF), the matching u32/i32 vectors, and the two double vectors
/// of N/2 lanes that hold the positions of its lower and upper half.
template <class DF>
using VF = hn::Vec<DF>;
template <class DF>
using DU = hn::RebindToUnsigned<DF>;
template <class DF>
using DI = hn::RebindToSigned<DF>;
template <class DF>
using VU = hn::Vec<DU<DF>>;
template <class DF>
using VI = hn::Vec<DI<DF>>;
#if HWY_TARGET == HWY_SCALAR
// One lane: the "halves" are the same single double.
template <class DF>
using DD = hn::Rebind<double, DF>;
#else
template <class DF>
using DD = hn::Rebind<double, hn::Half<DF>>;
#endif
template <class DF>
using VD = hn::Vec<DD<DF>>;

/// Positions of N lanes per axis, in double, split into lower and upper halves.
template <class DF>
struct Positions {
  VD<DF> lo[4];
  VD<DF> hi[4];
};

/// Bit a set: every lane of axis a of `p` holds the same number (a row of a texture on a plane
/// of constant z has y and z the same in every lane). Only y and z are looked at.
template <class DF>
HWY_INLINE int LaneUniformAxes(DF df, const Positions<DF>& p) {
  const DD<DF> dd;
  (void)df;
  int uniform = 0;
  for (int a = 1; a < 3; ++a) {
    const auto first = hn::Set(dd, hn::GetLane(p.lo[a]));
    if (hn::AllTrue(dd, hn::Eq(p.lo[a], first)) && hn::AllTrue(dd, hn::Eq(p.hi[a], first))) {
      uniform |= 1 << a;
    }
  }
  return uniform;
}

/// floor() that keeps the sign of zero on every target (EMU128's Floor turns -0 into +0).
template <class V>
HWY_INLINE V FloorExact(V v) {
#if HWY_TARGET == HWY_EMU128 || HWY_TARGET == HWY_SCALAR
  const hn::DFromV<V> d;
  return hn::IfThenElse(hn::Eq(v, hn::Zero(d)), v, hn::Floor(v));
#else
  return hn::Floor(v);
#endif
}

/// a + t (b - a), without fused multiply-add.
template <class V>
HWY_INLINE V Lerp(V a, V b, V t) {
  return hn::Add(a, hn::Mul(t, hn::Sub(b, a)));
}

/// Flips the sign of `v` where the sign bit of `sign` is set.
template <class DF>
HWY_INLINE VF<DF> FlipSign(DF df, VF<DF> v, VF<DF> sign) {
  return hn::Xor(v, hn::And(sign, hn::SignBit(df)));
}

/// Perlin's quintic fade 6t^5 - 15t^4 + 10t^3, evaluated as t^3 (1 - w (3 - 6w)) with
/// w = t - 1: the same polynomial without the cancellation of 10 - 15t + 6t^2 near t = 1
/// (that form loses ~16 ulp there, which shows up as noise in finite differences).
template <class DF>
HWY_INLINE VF<DF> Fade(DF df, VF<DF> t, VF<DF> t_minus_one) {
  const auto& w = t_minus_one;
  const auto inner = hn::Sub(hn::Set(df, 1.0f),
                             hn::Mul(w, hn::Sub(hn::Set(df, 3.0f), hn::Mul(hn::Set(df, 6.0f), w))));
  return hn::Mul(hn::Mul(hn::Mul(t, t), t), inner);
}

/// Derivative of Fade: 30 t^2 (t - 1)^2.
template <class DF>
HWY_INLINE VF<DF> FadeDerivative(DF df, VF<DF> t) {
  const auto s = hn::Sub(t, hn::Set(df, 1.0f));
  return hn::Mul(hn::Set(df, 30.0f), hn::Mul(hn::Mul(t, t), hn::Mul(s, s)));
}

/// Widens the lower / upper half of a float vector to double.
template <class DF>
HWY_INLINE VD<DF> PromoteLower(DF df, VF<DF> v) {
  (void)df;
#if HWY_TARGET == HWY_SCALAR
  return hn::PromoteTo(DD<DF>(), v);
#else
  return hn::PromoteTo(DD<DF>(), hn::LowerHalf(hn::Half<DF>(), v));
#endif
}
template <class DF>
HWY_INLINE VD<DF> PromoteUpper(DF df, VF<DF> v) {
  (void)df;
#if HWY_TARGET == HWY_SCALAR
  return hn::PromoteTo(DD<DF>(), v);
#else
  return hn::PromoteTo(DD<DF>(), hn::UpperHalf(hn::Half<DF>(), v));
#endif
}

/// Narrows two double halves to one float vector (round to nearest).
template <class DF>
HWY_INLINE VF<DF> DemoteHalves(DF df, VD<DF> lo, VD<DF> hi) {
#if HWY_TARGET == HWY_AVX3
  if constexpr (std::is_same_v<DF, hn::Full512<float>>) {
    // Highway's Combine zero-extends the lower half first: one instruction more per call.
    const __m256 lower = _mm512_cvtpd_ps(lo.raw);
    return VF<DF>{_mm512_insertf32x8(_mm512_castps256_ps512(lower), _mm512_cvtpd_ps(hi.raw), 1)};
  }
#endif
#if HWY_TARGET == HWY_SCALAR
  (void)hi;
  return hn::DemoteTo(df, lo);
#else
  const hn::Half<DF> dh;
  return hn::Combine(df, hn::DemoteTo(dh, hi), hn::DemoteTo(dh, lo));
#endif
}

/// Low and high 32-bit words of the 64-bit patterns of two double halves, as u32 lanes.
template <class DF>
HWY_INLINE void SplitWords(DF df, VD<DF> lo, VD<DF> hi, VU<DF>& low, VU<DF>& high) {
  const DU<DF> du;
  (void)df;
#if HWY_TARGET == HWY_SCALAR
  (void)hi;
  const hn::RebindToUnsigned<DD<DF>> du64;
  const auto bits = hn::BitCast(du64, lo);
  low = hn::TruncateTo(du, bits);
  high = hn::TruncateTo(du, hn::ShiftRight<32>(bits));
#else
  const auto bits_lo = hn::BitCast(du, lo);
  const auto bits_hi = hn::BitCast(du, hi);
  low = hn::ConcatEven(du, bits_hi, bits_lo);
  high = hn::ConcatOdd(du, bits_hi, bits_lo);
#endif
}

}  // namespace texgen::procedural::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // include guard toggle
