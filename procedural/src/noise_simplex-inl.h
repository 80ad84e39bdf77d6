// Internal: simplex gradient noise in 2D and 3D (Perlin 2001, formulated as Gustavson's
// reference), value and analytic gradient from one kernel. Per-target header.
//
// 3D is exact far from the origin: the skew factors 1/3 and 1/6 are rational, so the integer
// part of the skew is split off in double and only small local offsets reach float. 2D's
// factors are irrational: its offsets are computed in double and lose ~|q| 2^-52 cells.

#if defined(TEXGEN_NOISE_SIMPLEX_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TEXGEN_NOISE_SIMPLEX_INL_H_
#undef TEXGEN_NOISE_SIMPLEX_INL_H_
#else
#define TEXGEN_NOISE_SIMPLEX_INL_H_
#endif

#include "noise_gradient-inl.h"
#include "noise_lattice-inl.h"
#include "noise_simd-inl.h"

HWY_BEFORE_NAMESPACE();
namespace texgen::procedural::detail::HWY_NAMESPACE {

/// Keys of lattice index C and C + 1 on one axis (C exact integers in double, aperiodic).
template <class DF>
HWY_INLINE void AxisKeys(DF df, VD<DF> c_lo, VD<DF> c_hi, int axis, VU<DF> base, VU<DF>& k0,
                         VU<DF>& k1) {
  const auto prime_low = kPrimeLow[static_cast<std::size_t>(axis)];
  const auto prime_high = kPrimeHigh[static_cast<std::size_t>(axis)];
  VU<DF> low, high;
  IndexWords(df, c_lo, c_hi, low, high);
  k0 = KeyOf(df, low, high, prime_low, prime_high, base);
  k1 = NextKey(df, k0, low, prime_low, prime_high);
}

/// Adds one simplex corner's contribution (r2 = squared radius of the kernel).
template <int kDims, bool kGrad, class DF>
HWY_INLINE void SimplexCorner(DF df, VU<DF> key, const VF<DF>* x, float r2, VF<DF>& value,
                              VF<DF>* grad) {
  auto falloff = hn::Set(df, r2);
  TEXGEN_NOISE_UNROLL
  for (int a = 0; a < kDims; ++a) falloff = hn::Sub(falloff, hn::Mul(x[a], x[a]));
  falloff = hn::Max(falloff, hn::Zero(df));
  const auto t2 = hn::Mul(falloff, falloff);
  const auto t4 = hn::Mul(t2, t2);
  VF<DF> g[kDims];
  const auto dot = GradientDot<kDims, kGrad>(df, MixCorner(df, key), x, g);
  value = hn::Add(value, hn::Mul(t4, dot));
  if constexpr (kGrad) {
    // d/dx [t^4 (g.x)] = t^4 g - 8 t^3 (g.x) x
    const auto k = hn::Mul(hn::Mul(hn::Set(df, -8.0f), hn::Mul(t2, falloff)), dot);
    TEXGEN_NOISE_UNROLL
    for (int a = 0; a < kDims; ++a) {
      grad[a] = hn::Add(grad[a], hn::Add(hn::Mul(t4, g[a]), hn::Mul(k, x[a])));
    }
  }
}

/// Scales bringing simplex noise to about [-1, 1].
inline constexpr float kSimplexScale2 = 45.0f;
inline constexpr float kSimplexScale3 = 76.0f;

struct SimplexBasis3 {
  static constexpr int kDimensions = 3;

  template <bool kGrad, bool kPeriodic, class DF>
  static HWY_INLINE void Eval(DF df, const FractalPlan& /*plan*/, const OctaveLanes<DF>& octave,
                              const Positions<DF>& q, VF<DF>& value, VF<DF>* grad) {
    const DD<DF> dd;
    const DU<DF> du;
    VD<DF> f_lo[3], f_hi[3];
    VF<DF> r[3];
    TEXGEN_NOISE_UNROLL
    for (int a = 0; a < 3; ++a) {
      f_lo[a] = FloorExact(q.lo[a]);
      f_hi[a] = FloorExact(q.hi[a]);
      r[a] = DemoteHalves(df, hn::Sub(q.lo[a], f_lo[a]), hn::Sub(q.hi[a], f_hi[a]));
    }
    // S = Fx + Fy + Fz = 3 m + k with k in {0, 1, 2}: the skew's integer part is m.
    auto split = [&](VD<DF> s, VD<DF>& m, VD<DF>& k) {
      const auto three = hn::Set(dd, 3.0);
      const auto one = hn::Set(dd, 1.0);
      m = FloorExact(hn::Mul(s, hn::Set(dd, 1.0 / 3.0)));
      k = hn::Sub(s, hn::Mul(three, m));
      const auto low = hn::Lt(k, hn::Zero(dd));
      m = hn::IfThenElse(low, hn::Sub(m, one), m);
      k = hn::IfThenElse(low, hn::Add(k, three), k);
      const auto high = hn::Ge(k, three);
      m = hn::IfThenElse(high, hn::Add(m, one), m);
      k = hn::IfThenElse(high, hn::Sub(k, three), k);
    };
    VD<DF> m_lo, m_hi, k_lo, k_hi;
    split(hn::Add(hn::Add(f_lo[0], f_lo[1]), f_lo[2]), m_lo, k_lo);
    split(hn::Add(hn::Add(f_hi[0], f_hi[1]), f_hi[2]), m_hi, k_hi);
    const auto k = DemoteHalves(df, k_lo, k_hi);
    const auto skew =
        hn::Mul(hn::Add(hn::Add(hn::Add(k, r[0]), r[1]), r[2]), hn::Set(df, 1.0f / 3.0f));
    VF<DF> cell[3];
    TEXGEN_NOISE_UNROLL
    for (int a = 0; a < 3; ++a) cell[a] = hn::Floor(hn::Add(r[a], skew));  // 0, 1 or 2
    const auto unskew =
        hn::Mul(hn::Add(hn::Add(hn::Add(k, cell[0]), cell[1]), cell[2]), hn::Set(df, 1.0f / 6.0f));
    VF<DF> x0[3];
    VU<DF> k0[3], k1[3];
    TEXGEN_NOISE_UNROLL
    for (int a = 0; a < 3; ++a) {
      x0[a] = hn::Add(hn::Sub(r[a], cell[a]), unskew);
      const auto c_lo = hn::Add(hn::Add(f_lo[a], m_lo), PromoteLower(df, cell[a]));
      const auto c_hi = hn::Add(hn::Add(f_hi[a], m_hi), PromoteUpper(df, cell[a]));
      AxisKeys(df, c_lo, c_hi, a, AxisBase(df, octave, a), k0[a], k1[a]);
    }
    // Which simplex: the first corner steps along the largest offset, the second along the
    // two largest.
    const auto xy = hn::Ge(x0[0], x0[1]);
    const auto yz = hn::Ge(x0[1], x0[2]);
    const auto xz = hn::Ge(x0[0], x0[2]);
    const hn::Mask<DF> step1[3] = {hn::And(xy, xz), hn::AndNot(xy, yz),
                                   hn::AndNot(xz, hn::Not(yz))};
    const hn::Mask<DF> step2[3] = {hn::Or(xy, xz), hn::Or(hn::Not(xy), yz),
                                   hn::Not(hn::And(xz, yz))};
    const float g3 = 1.0f / 6.0f;
    VF<DF> x1[3], x2[3], x3[3];
    VU<DF> key1, key2, key0, key3;
    TEXGEN_NOISE_UNROLL
    for (int a = 0; a < 3; ++a) {
      const auto one = hn::Set(df, 1.0f);
      x1[a] = hn::Add(hn::Sub(x0[a], hn::IfThenElseZero(step1[a], one)), hn::Set(df, g3));
      x2[a] = hn::Add(hn::Sub(x0[a], hn::IfThenElseZero(step2[a], one)), hn::Set(df, 2.0f * g3));
      x3[a] = hn::Add(hn::Sub(x0[a], one), hn::Set(df, 3.0f * g3));
      const auto c1 = hn::IfThenElse(hn::RebindMask(du, step1[a]), k1[a], k0[a]);
      const auto c2 = hn::IfThenElse(hn::RebindMask(du, step2[a]), k1[a], k0[a]);
      key0 = a == 0 ? k0[a] : hn::Xor(key0, k0[a]);
      key1 = a == 0 ? c1 : hn::Xor(key1, c1);
      key2 = a == 0 ? c2 : hn::Xor(key2, c2);
      key3 = a == 0 ? k1[a] : hn::Xor(key3, k1[a]);
    }
    value = hn::Zero(df);
    if constexpr (kGrad) {
      TEXGEN_NOISE_UNROLL
      for (int a = 0; a < 3; ++a) grad[a] = hn::Zero(df);
    }
    SimplexCorner<3, kGrad>(df, key0, x0, 0.5f, value, grad);
    SimplexCorner<3, kGrad>(df, key1, x1, 0.5f, value, grad);
    SimplexCorner<3, kGrad>(df, key2, x2, 0.5f, value, grad);
    SimplexCorner<3, kGrad>(df, key3, x3, 0.5f, value, grad);
    const auto scale = hn::Set(df, kSimplexScale3);
    value = hn::Mul(value, scale);
    if constexpr (kGrad) {
      TEXGEN_NOISE_UNROLL
      for (int a = 0; a < 3; ++a) grad[a] = hn::Mul(grad[a], scale);
    }
  }
};

struct SimplexBasis2 {
  static constexpr int kDimensions = 2;

  template <bool kGrad, bool kPeriodic, class DF>
  static HWY_INLINE void Eval(DF df, const FractalPlan& /*plan*/, const OctaveLanes<DF>& octave,
                              const Positions<DF>& q, VF<DF>& value, VF<DF>* grad) {
    const DD<DF> dd;
    const DU<DF> du;
    const double f2 = 0.36602540378443864676;  // (sqrt(3) - 1) / 2
    const double g2 = 0.21132486540518711775;  // (3 - sqrt(3)) / 6
    const auto skew_lo = hn::Mul(hn::Add(q.lo[0], q.lo[1]), hn::Set(dd, f2));
    const auto skew_hi = hn::Mul(hn::Add(q.hi[0], q.hi[1]), hn::Set(dd, f2));
    VD<DF> c_lo[2], c_hi[2];
    TEXGEN_NOISE_UNROLL
    for (int a = 0; a < 2; ++a) {
      c_lo[a] = FloorExact(hn::Add(q.lo[a], skew_lo));
      c_hi[a] = FloorExact(hn::Add(q.hi[a], skew_hi));
    }
    const auto unskew_lo = hn::Mul(hn::Add(c_lo[0], c_lo[1]), hn::Set(dd, g2));
    const auto unskew_hi = hn::Mul(hn::Add(c_hi[0], c_hi[1]), hn::Set(dd, g2));
    VF<DF> x0[2];
    VU<DF> k0[2], k1[2];
    TEXGEN_NOISE_UNROLL
    for (int a = 0; a < 2; ++a) {
      x0[a] = DemoteHalves(df, hn::Add(hn::Sub(q.lo[a], c_lo[a]), unskew_lo),
                           hn::Add(hn::Sub(q.hi[a], c_hi[a]), unskew_hi));
      AxisKeys(df, c_lo[a], c_hi[a], a, AxisBase(df, octave, a), k0[a], k1[a]);
    }
    const auto x_first = hn::Gt(x0[0], x0[1]);
    const hn::Mask<DF> step1[2] = {x_first, hn::Not(x_first)};
    const float g2f = static_cast<float>(g2);
    VF<DF> x1[2], x2[2];
    VU<DF> key0, key1, key2;
    TEXGEN_NOISE_UNROLL
    for (int a = 0; a < 2; ++a) {
      const auto one = hn::Set(df, 1.0f);
      x1[a] = hn::Add(hn::Sub(x0[a], hn::IfThenElseZero(step1[a], one)), hn::Set(df, g2f));
      x2[a] = hn::Add(hn::Sub(x0[a], one), hn::Set(df, 2.0f * g2f));
      const auto c1 = hn::IfThenElse(hn::RebindMask(du, step1[a]), k1[a], k0[a]);
      key0 = a == 0 ? k0[a] : hn::Xor(key0, k0[a]);
      key1 = a == 0 ? c1 : hn::Xor(key1, c1);
      key2 = a == 0 ? k1[a] : hn::Xor(key2, k1[a]);
    }
    value = hn::Zero(df);
    if constexpr (kGrad) {
      grad[0] = hn::Zero(df);
      grad[1] = hn::Zero(df);
    }
    SimplexCorner<2, kGrad>(df, key0, x0, 0.5f, value, grad);
    SimplexCorner<2, kGrad>(df, key1, x1, 0.5f, value, grad);
    SimplexCorner<2, kGrad>(df, key2, x2, 0.5f, value, grad);
    const auto scale = hn::Set(df, kSimplexScale2);
    value = hn::Mul(value, scale);
    if constexpr (kGrad) {
      grad[0] = hn::Mul(grad[0], scale);
      grad[1] = hn::Mul(grad[1], scale);
    }
  }
};

}  // namespace texgen::procedural::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // include guard toggle
