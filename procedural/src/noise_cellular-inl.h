// Internal: Worley cellular noise in 2D and 3D: F1, F2 or F2 - F1 of the distances to the
// jittered feature points of the 3^D surrounding cells, Euclidean, Manhattan or Chebyshev,
// with the analytic gradient. Per-target header.

#if defined(TEXGEN_NOISE_CELLULAR_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TEXGEN_NOISE_CELLULAR_INL_H_
#undef TEXGEN_NOISE_CELLULAR_INL_H_
#else
#define TEXGEN_NOISE_CELLULAR_INL_H_
#endif

#include "noise_lattice-inl.h"
#include "noise_plan.h"
#include "noise_simd-inl.h"

HWY_BEFORE_NAMESPACE();
namespace texgen::procedural::detail::HWY_NAMESPACE {

/// One axis: fraction in the cell and the keys of lattice indices X - 1, X, X + 1.
template <class DF>
struct AxisNeighbours {
  VF<DF> t;
  VU<DF> key[3];
};

template <class DF>
HWY_INLINE AxisNeighbours<DF> SplitAxisNeighbours(DF df, VD<DF> q_lo, VD<DF> q_hi, int axis,
                                                  bool periodic, const OctaveLanes<DF>& octave) {
  const DD<DF> dd;
  const DU<DF> du;
  const auto a = static_cast<std::size_t>(axis);
  const VU<DF> base = AxisBase(df, octave, axis);
  const auto prime_low = kPrimeLow[static_cast<std::size_t>(axis)];
  const auto prime_high = kPrimeHigh[static_cast<std::size_t>(axis)];
  const auto f_lo = FloorExact(q_lo);
  const auto f_hi = FloorExact(q_hi);
  AxisNeighbours<DF> out;
  out.t = DemoteHalves(df, hn::Sub(q_lo, f_lo), hn::Sub(q_hi, f_hi));
  VU<DF> low, high;
  if (!periodic) {
    IndexWords(df, f_lo, f_hi, low, high);
    const auto key = KeyOf(df, low, high, prime_low, prime_high, base);
    const auto carry = hn::Eq(low, hn::Set(du, 0xFFFFFFFFu));
    const auto borrow = hn::Eq(low, hn::Zero(du));
    out.key[1] = key;
    out.key[2] = hn::Add(hn::Add(key, hn::Set(du, prime_low)),
                         hn::IfThenElseZero(carry, hn::Set(du, prime_high)));
    out.key[0] = hn::Sub(hn::Sub(key, hn::Set(du, prime_low)),
                         hn::IfThenElseZero(borrow, hn::Set(du, prime_high)));
    return out;
  }
  const auto p_lo = octave.period_lo[a];
  const auto p_hi = octave.period_hi[a];
  const auto one = hn::Set(dd, 1.0);
  const VD<DF> w_lo = WrapIndex(df, f_lo, p_lo, octave.inv_period_lo[a]);
  const VD<DF> w_hi = WrapIndex(df, f_hi, p_hi, octave.inv_period_hi[a]);
  const VD<DF> index_lo[3] = {
      hn::IfThenElse(hn::Eq(w_lo, hn::Zero(dd)), hn::Sub(p_lo, one), hn::Sub(w_lo, one)), w_lo,
      hn::IfThenElse(hn::Ge(hn::Add(w_lo, one), p_lo), hn::Zero(dd), hn::Add(w_lo, one))};
  const VD<DF> index_hi[3] = {
      hn::IfThenElse(hn::Eq(w_hi, hn::Zero(dd)), hn::Sub(p_hi, one), hn::Sub(w_hi, one)), w_hi,
      hn::IfThenElse(hn::Ge(hn::Add(w_hi, one), p_hi), hn::Zero(dd), hn::Add(w_hi, one))};
  TEXGEN_NOISE_UNROLL
  for (int i = 0; i < 3; ++i) {
    IndexWords(df, index_lo[i], index_hi[i], low, high);
    out.key[i] = KeyOf(df, low, high, prime_low, prime_high, base);
  }
  return out;
}

/// Feature point of a cell in [0.5 - jitter/2, 0.5 + jitter/2]^D, 10 hash bits per axis.
template <int kDims, class DF>
HWY_INLINE void FeaturePoint(DF df, VU<DF> key, float jitter, VF<DF>* offset) {
  const DU<DF> du;
  auto h = MixCorner(df, key);
  h = hn::Mul(hn::Xor(h, hn::ShiftRight<15>(h)), hn::Set(du, 0x2C1B3C6Du));
  const auto unit = hn::Set(df, 1.0f / 1024.0f);
  const auto half_step = hn::Set(df, 1.0f / 2048.0f);
  const auto mask = hn::Set(du, 1023u);
  const VU<DF> bits[3] = {hn::And(hn::ShiftRight<22>(h), mask),
                          hn::And(hn::ShiftRight<12>(h), mask),
                          hn::And(hn::ShiftRight<2>(h), mask)};
  TEXGEN_NOISE_UNROLL
  for (int a = 0; a < kDims; ++a) {
    const auto u =
        hn::Add(hn::Mul(hn::ConvertTo(df, hn::BitCast(DI<DF>(), bits[a])), unit), half_step);
    offset[a] =
        hn::Add(hn::Set(df, 0.5f), hn::Mul(hn::Set(df, jitter), hn::Sub(u, hn::Set(df, 0.5f))));
  }
}

/// Distance of offset d under the metric (Euclidean: squared; square-rooted at the end).
template <int kDims, class DF>
HWY_INLINE VF<DF> MetricOf(DF df, CellDistance metric, const VF<DF>* d) {
  auto m = hn::Zero(df);
  TEXGEN_NOISE_UNROLL
  for (int a = 0; a < kDims; ++a) {
    if (metric == CellDistance::euclidean) {
      m = hn::Add(m, hn::Mul(d[a], d[a]));
    } else if (metric == CellDistance::manhattan) {
      m = hn::Add(m, hn::Abs(d[a]));
    } else {
      m = hn::Max(m, hn::Abs(d[a]));
    }
  }
  return m;
}

/// Gradient with respect to the point of distance(point, feature), d = feature - point.
template <int kDims, class DF>
HWY_INLINE void MetricGradient(DF df, CellDistance metric, const VF<DF>* d, VF<DF> distance,
                               VF<DF>* grad) {
  const auto sign_bit = hn::SignBit(df);
  const auto minus_one = hn::Set(df, -1.0f);
  if (metric == CellDistance::euclidean) {
    // -d / |d|, 0 at the feature point itself.
    const auto inv = hn::IfThenElseZero(hn::Gt(distance, hn::Zero(df)),
                                        hn::Div(minus_one, hn::Max(distance, hn::Set(df, 1e-30f))));
    TEXGEN_NOISE_UNROLL
    for (int a = 0; a < kDims; ++a) grad[a] = hn::Mul(d[a], inv);
    return;
  }
  if (metric == CellDistance::manhattan) {
    TEXGEN_NOISE_UNROLL
    for (int a = 0; a < kDims; ++a) grad[a] = hn::Xor(minus_one, hn::And(d[a], sign_bit));
    return;
  }
  // Chebyshev: only the first axis reaching the maximum moves the distance.
  auto taken = hn::Lt(hn::Zero(df), hn::Zero(df));
  TEXGEN_NOISE_UNROLL
  for (int a = 0; a < kDims; ++a) {
    const auto is_max = hn::AndNot(taken, hn::Ge(hn::Abs(d[a]), distance));
    grad[a] = hn::IfThenElseZero(is_max, hn::Xor(minus_one, hn::And(d[a], sign_bit)));
    taken = hn::Or(taken, is_max);
  }
}

/// Worley cellular noise, kDims = 2 or 3. Value: F1, F2 or F2 - F1 in cells (F1 about 0..1).
template <int kDims>
struct CellularBasis {
  static constexpr int kDimensions = kDims;

  template <bool kGrad, bool kPeriodic, class DF>
  static HWY_INLINE void Eval(DF df, const FractalPlan& plan, const OctaveLanes<DF>& octave,
                              const Positions<DF>& q, VF<DF>& value, VF<DF>* grad) {
    AxisNeighbours<DF> axes[kDims];
    TEXGEN_NOISE_UNROLL
    for (int a = 0; a < kDims; ++a) {
      const bool periodic = kPeriodic && plan.periodic_axis[static_cast<std::size_t>(a)];
      axes[a] = SplitAxisNeighbours(df, q.lo[a], q.hi[a], a, periodic, octave);
    }
    const auto far = hn::Set(df, 1e30f);
    auto f1 = far;
    auto f2 = far;
    VF<DF> d1[kDims], d2[kDims];
    TEXGEN_NOISE_UNROLL
    for (int a = 0; a < kDims; ++a) {
      d1[a] = hn::Zero(df);
      d2[a] = hn::Zero(df);
    }
    constexpr int kCells = kDims == 2 ? 9 : 27;
    TEXGEN_NOISE_UNROLL
    for (int cell = 0; cell < kCells; ++cell) {
      int digits[3] = {cell % 3, (cell / 3) % 3, cell / 9};
      VU<DF> key = axes[0].key[digits[0]];
      TEXGEN_NOISE_UNROLL
      for (int a = 1; a < kDims; ++a) key = hn::Xor(key, axes[a].key[digits[a]]);
      VF<DF> offset[kDims];
      FeaturePoint<kDims>(df, key, plan.jitter, offset);
      VF<DF> d[kDims];
      TEXGEN_NOISE_UNROLL
      for (int a = 0; a < kDims; ++a) {
        d[a] =
            hn::Sub(hn::Add(hn::Set(df, static_cast<float>(digits[a] - 1)), offset[a]), axes[a].t);
      }
      const auto m = MetricOf<kDims>(df, plan.distance, d);
      const auto nearer1 = hn::Lt(m, f1);
      const auto nearer2 = hn::Lt(m, f2);
      f2 = hn::IfThenElse(nearer1, f1, hn::IfThenElse(nearer2, m, f2));
      f1 = hn::IfThenElse(nearer1, m, f1);
      if constexpr (kGrad) {
        TEXGEN_NOISE_UNROLL
        for (int a = 0; a < kDims; ++a) {
          d2[a] = hn::IfThenElse(nearer1, d1[a], hn::IfThenElse(nearer2, d[a], d2[a]));
          d1[a] = hn::IfThenElse(nearer1, d[a], d1[a]);
        }
      }
    }
    if (plan.distance == CellDistance::euclidean) {
      f1 = hn::Sqrt(f1);
      f2 = hn::Sqrt(f2);
    }
    value = plan.feature == CellFeature::f1
                ? f1
                : (plan.feature == CellFeature::f2 ? f2 : hn::Sub(f2, f1));
    if constexpr (kGrad) {
      VF<DF> g1[kDims], g2[kDims];
      MetricGradient<kDims>(df, plan.distance, d1, f1, g1);
      MetricGradient<kDims>(df, plan.distance, d2, f2, g2);
      TEXGEN_NOISE_UNROLL
      for (int a = 0; a < kDims; ++a) {
        grad[a] = plan.feature == CellFeature::f1
                      ? g1[a]
                      : (plan.feature == CellFeature::f2 ? g2[a] : hn::Sub(g2[a], g1[a]));
      }
    }
  }
};

}  // namespace texgen::procedural::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // include guard toggle
