// Internal: improved gradient noise (Perlin 2002) in 2D, 3D and 4D, value and analytic
// gradient from one kernel. Per-target header.

#if defined(TEXGEN_NOISE_GRADIENT_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TEXGEN_NOISE_GRADIENT_INL_H_
#undef TEXGEN_NOISE_GRADIENT_INL_H_
#else
#define TEXGEN_NOISE_GRADIENT_INL_H_
#endif

#include <type_traits>

#include "noise_gradient_cell-inl.h"
#include "noise_gradient_sides-inl.h"
#include "noise_interp-inl.h"
#include "noise_lattice-inl.h"
#include "noise_simd-inl.h"

HWY_BEFORE_NAMESPACE();
namespace texgen::procedural::detail::HWY_NAMESPACE {

/// Sign mask (bit 31) from bit `kBit` of small integers g.
template <int kBit, class DF>
HWY_INLINE VF<DF> SignFromBit(DF df, VU<DF> g) {
  const DU<DF> du;
  return hn::BitCast(df, hn::ShiftLeft<31 - kBit>(hn::And(g, hn::Set(du, 1u << kBit))));
}

/// Dot product of a 2D corner gradient with the offset (x, y). 8 gradients (±1, ±2) and
/// (±2, ±1) from the top 3 hash bits; `g` receives the gradient when kGrad.
template <bool kGrad, class DF>
HWY_INLINE VF<DF> GradientDot2(DF df, VU<DF> hash, const VF<DF>* p, VF<DF>* g) {
  const DU<DF> du;
  const auto bits = hn::ShiftRight<29>(hash);
  const auto swap = hn::RebindMask(df, hn::Ne(hn::And(bits, hn::Set(du, 4u)), hn::Zero(du)));
  const auto u = hn::IfThenElse(swap, p[1], p[0]);
  const auto v = hn::IfThenElse(swap, p[0], p[1]);
  const auto s1 = SignFromBit<0>(df, bits);
  const auto s2 = SignFromBit<1>(df, bits);
  if constexpr (kGrad) {
    const auto one = hn::Set(df, 1.0f);
    const auto su = hn::Xor(one, s1);
    const auto sv2 = hn::Xor(hn::Set(df, 2.0f), s2);
    g[0] = hn::IfThenElse(swap, sv2, su);
    g[1] = hn::IfThenElse(swap, su, sv2);
  }
  return hn::Add(hn::Xor(u, s1), hn::Xor(hn::Add(v, v), s2));
}

/// Perlin's reference 3D gradient choice from the top 4 hash bits, its components in g (the
/// same numbers on every target). 16-lane AVX3 vectors look them up in registers; other
/// vectors select them.
template <class DF>
HWY_INLINE void Gradient3Of(DF df, VU<DF> hash, VF<DF>* g) {
  const DI<DF> di;
  const auto bits = hn::ShiftRight<28>(hash);
  VF<DF> gx, gy, gz;
  bool looked_up = false;
#if HWY_TARGET == HWY_AVX3
  if constexpr (std::is_same_v<DF, hn::Full512<float>>) {
    const auto index = hn::IndicesFromVec(df, hn::BitCast(di, bits));
    gx = hn::TableLookupLanes(hn::Load(df, kGradient3X), index);
    gy = hn::TableLookupLanes(hn::Load(df, kGradient3Y), index);
    gz = hn::TableLookupLanes(hn::Load(df, kGradient3Z), index);
    looked_up = true;
  }
#endif
  if (!looked_up) {
    // Perlin's grad(): u = h < 8 ? x : y; v = h < 4 ? y : (h == 12 || h == 14 ? x : z).
    const auto g13 = hn::And(hn::BitCast(di, bits), hn::Set(di, 13));
    const auto u_is_x = hn::RebindMask(df, hn::Lt(g13, hn::Set(di, 8)));
    const auto v_is_y = hn::RebindMask(df, hn::Lt(g13, hn::Set(di, 2)));
    const auto v_is_x = hn::RebindMask(df, hn::Eq(g13, hn::Set(di, 12)));
    const auto one = hn::Set(df, 1.0f);
    const auto su = hn::Xor(one, SignFromBit<0>(df, bits));
    const auto sv = hn::Xor(one, SignFromBit<1>(df, bits));
    gx = hn::Add(hn::IfThenElseZero(u_is_x, su), hn::IfThenElseZero(v_is_x, sv));
    gy = hn::Add(hn::IfThenZeroElse(u_is_x, su), hn::IfThenElseZero(v_is_y, sv));
    gz = hn::IfThenZeroElse(hn::Or(v_is_x, v_is_y), sv);
  }
  g[0] = gx;
  g[1] = gy;
  g[2] = gz;
}

/// 32 edge gradients of the tesseract (one zero component, three ±1), top 5 hash bits.
template <bool kGrad, class DF>
HWY_INLINE VF<DF> GradientDot4(DF df, VU<DF> hash, const VF<DF>* p, VF<DF>* g) {
  const DI<DF> di;
  const auto bits = hn::ShiftRight<27>(hash);
  const auto gi = hn::BitCast(di, bits);
  const auto below24 = hn::RebindMask(df, hn::Lt(gi, hn::Set(di, 24)));
  const auto below16 = hn::RebindMask(df, hn::Lt(gi, hn::Set(di, 16)));
  const auto below8 = hn::RebindMask(df, hn::Lt(gi, hn::Set(di, 8)));
  const auto u = hn::IfThenElse(below24, p[0], p[1]);
  const auto v = hn::IfThenElse(below16, p[1], p[2]);
  const auto w = hn::IfThenElse(below8, p[2], p[3]);
  const auto s1 = SignFromBit<0>(df, bits);
  const auto s2 = SignFromBit<1>(df, bits);
  const auto s3 = SignFromBit<2>(df, bits);
  if constexpr (kGrad) {
    const auto one = hn::Set(df, 1.0f);
    const auto su = hn::Xor(one, s1);
    const auto sv = hn::Xor(one, s2);
    const auto sw = hn::Xor(one, s3);
    g[0] = hn::IfThenElseZero(below24, su);
    g[1] = hn::Add(hn::IfThenZeroElse(below24, su), hn::IfThenElseZero(below16, sv));
    g[2] = hn::Add(hn::IfThenZeroElse(below16, sv), hn::IfThenElseZero(below8, sw));
    g[3] = hn::IfThenZeroElse(below8, sw);
  }
  return hn::Add(hn::Add(hn::Xor(u, s1), hn::Xor(v, s2)), hn::Xor(w, s3));
}

/// Dot product of Perlin's 3D gradient with the offset p: g.x x + g.y y + g.z z (simplex noise's
/// corners; the 3D gradient noise blends the parts of its dots, EvalCell3).
template <bool kGrad, class DF>
HWY_INLINE VF<DF> GradientDot3(DF df, VU<DF> hash, const VF<DF>* p, VF<DF>* g) {
  VF<DF> c[3];
  Gradient3Of(df, hash, c);
  if constexpr (kGrad) {
    for (int a = 0; a < 3; ++a) g[a] = c[a];
  }
  return hn::Add(hn::Add(hn::Mul(c[0], p[0]), hn::Mul(c[1], p[1])), hn::Mul(c[2], p[2]));
}

template <int kDims, bool kGrad, class DF>
HWY_INLINE VF<DF> GradientDot(DF df, VU<DF> hash, const VF<DF>* p, VF<DF>* g) {
  if constexpr (kDims == 2) {
    return GradientDot2<kGrad>(df, hash, p, g);
  } else if constexpr (kDims == 3) {
    return GradientDot3<kGrad>(df, hash, p, g);
  } else {
    return GradientDot4<kGrad>(df, hash, p, g);
  }
}

/// Gradient noise from its corner dots (value) and corner gradients (grad, when kGrad) with the
/// fades of fractions t: Perlin's multilinear blend (2D and 4D; 3D regroups it, see
/// noise_gradient_sides-inl.h). Overwrites dots and corner_grad.
template <int kDims, bool kGrad, class DF>
HWY_INLINE void BlendGradientCorners(DF df, VF<DF>* dots, VF<DF> (*corner_grad)[1 << kDims],
                                     const VF<DF>* fade, const VF<DF>* t, VF<DF>& value,
                                     VF<DF>* grad) {
  if constexpr (!kGrad) {
    (void)df, (void)corner_grad, (void)t, (void)grad;
    value = Multilinear<kDims>(dots, fade);
  } else {
    VF<DF> dfade[kDims];
    value = MultilinearWithDerivatives<kDims>(dots, fade, dfade);
    TEXGEN_NOISE_UNROLL
    for (int a = 0; a < kDims; ++a) {
      grad[a] = hn::Add(Multilinear<kDims>(corner_grad[a], fade),
                        hn::Mul(FadeDerivative(df, t[a]), dfade[a]));
    }
  }
}

/// Scale bringing 2D and 4D gradient noise to about [-1, 1] (3D needs none).
template <int kDims>
inline constexpr float kGradientNoiseScale = kDims == 2 ? 0.65f : 0.9f;

/// `keys[c]` = the XOR of the axis keys of corner c (bit a of c: the upper face on axis a).
template <int kDims, class DF>
HWY_INLINE void CornerKeys(const AxisCell<DF>* cell, VU<DF>* keys) {
  keys[0] = cell[0].k0;
  keys[1] = cell[0].k1;
  TEXGEN_NOISE_UNROLL
  for (int a = 1; a < kDims; ++a) {
    const int n = 1 << a;
    TEXGEN_NOISE_UNROLL
    for (int j = 0; j < n; ++j) {
      keys[j + n] = hn::Xor(keys[j], cell[a].k1);
      keys[j] = hn::Xor(keys[j], cell[a].k0);
    }
  }
}

/// Splits every axis of q into cells; `keys[c]` is the XOR of the axis keys of corner c.
/// kPeriodic false: no axis wraps (known at compile time).
template <int kDims, bool kPeriodic, class DF>
HWY_INLINE void LatticeCorners(DF df, const FractalPlan& plan, const OctaveLanes<DF>& octave,
                               const Positions<DF>& q, VF<DF>* t, VU<DF>* keys) {
  AxisCell<DF> cell[kDims];
  TEXGEN_NOISE_UNROLL
  for (int a = 0; a < kDims; ++a) {
    const bool periodic = kPeriodic && plan.periodic_axis[static_cast<std::size_t>(a)];
    cell[a] = SplitAxis(df, q.lo[a], q.hi[a], a, periodic, octave);
    t[a] = cell[a].t;
  }
  CornerKeys<kDims>(cell, keys);
}

/// 3D gradient noise at fractions t of the cell whose corner keys are `keys`: the y-z parts of
/// the dots and the gradients, blended by BlendCorners3.
template <bool kGrad, class DF>
HWY_INLINE void EvalCell3(DF df, const VF<DF>* t, const VU<DF>* keys, VF<DF>& value, VF<DF>* grad) {
  constexpr int kCorners = 8;
  VF<DF> offset[2][3];
  VF<DF> fade[3];
  TEXGEN_NOISE_UNROLL
  for (int a = 0; a < 3; ++a) {
    offset[0][a] = t[a];
    offset[1][a] = hn::Sub(t[a], hn::Set(df, 1.0f));
    fade[a] = Fade(df, t[a], offset[1][a]);
  }
  VF<DF> e[kCorners];
  VF<DF> g[3][kCorners];
  TEXGEN_NOISE_UNROLL
  for (int c = 0; c < kCorners; ++c) {
    VF<DF> corner[3];
    Gradient3Of(df, MixCorner(df, keys[c]), corner);
    e[c] = hn::Add(hn::Mul(corner[1], offset[(c >> 1) & 1][1]),
                   hn::Mul(corner[2], offset[(c >> 2) & 1][2]));
    TEXGEN_NOISE_UNROLL
    for (int a = 0; a < 3; ++a) g[a][c] = corner[a];
  }
  BlendCorners3<kGrad>(df, e, g, t, fade, value, grad);
}

/// 2D or 4D gradient noise at fractions t of the cell whose corner keys are `keys`, scaled to
/// about [-1, 1].
template <int kDims, bool kGrad, class DF>
HWY_INLINE void EvalMultilinear(DF df, const VF<DF>* t, const VU<DF>* keys, VF<DF>& value,
                                VF<DF>* grad) {
  constexpr int kCorners = 1 << kDims;
  VF<DF> offset[2][kDims];
  VF<DF> fade[kDims];
  TEXGEN_NOISE_UNROLL
  for (int a = 0; a < kDims; ++a) {
    offset[0][a] = t[a];
    offset[1][a] = hn::Sub(t[a], hn::Set(df, 1.0f));
    fade[a] = Fade(df, t[a], offset[1][a]);
  }
  VF<DF> dots[kCorners];
  VF<DF> corner_grad[kDims][kCorners];
  TEXGEN_NOISE_UNROLL
  for (int c = 0; c < kCorners; ++c) {
    VF<DF> p[kDims];
    TEXGEN_NOISE_UNROLL
    for (int a = 0; a < kDims; ++a) p[a] = offset[(c >> a) & 1][a];
    VF<DF> g[kDims];
    dots[c] = GradientDot<kDims, kGrad>(df, MixCorner(df, keys[c]), p, g);
    if constexpr (kGrad) {
      TEXGEN_NOISE_UNROLL
      for (int a = 0; a < kDims; ++a) corner_grad[a][c] = g[a];
    }
  }
  BlendGradientCorners<kDims, kGrad>(df, dots, corner_grad, fade, t, value, grad);
  const auto scale = hn::Set(df, kGradientNoiseScale<kDims>);
  value = hn::Mul(value, scale);
  if constexpr (kGrad) {
    TEXGEN_NOISE_UNROLL
    for (int a = 0; a < kDims; ++a) grad[a] = hn::Mul(grad[a], scale);
  }
}

/// Improved gradient noise, kDims = 2, 3 or 4. Value about [-1, 1]; `grad` (kGrad) is the
/// derivative with respect to the lattice coordinate q.
template <int kDims>
struct GradientBasis {
  static constexpr int kDimensions = kDims;
  /// Batch blocks whose lanes share a lattice cell can take FindCorners + EvalInCell (3D).
  static constexpr bool kHasOneCellKernel = kDims == 3;
  using Corners = CellCorners;
  /// LaneUniformAxes of a block in a row of a texture on a plane, which FindUniformCell serves.
  static constexpr int kRowAxes = kUniformYZ;

  /// FindCellCorners: the cell of lane 0 at position p0 (kept if `out` holds already);
  /// `row_epoch` changes whenever lane 0's y or z differs from the previous block's.
  template <bool kGrad>
  static HWY_INLINE void FindCorners(const double* p0, double frequency, std::uint32_t key,
                                     int uniform_axes, std::uint64_t row_epoch, Corners& out) {
    FindCellCorners<kGrad>(p0, frequency, key, uniform_axes, row_epoch, out);
  }
  /// Marks `corners` as holding nothing yet.
  static void ForgetCorners(Corners& corners) {
    corners.uniform_axes = -1;
    corners.yz_epoch = kNoRowEpoch;
  }

  /// Eval's result for a batch block (one octave, no periodic axis) whose lanes all lie in the
  /// cell of `corners` (FindCellCorners of lane 0); false, computing nothing, when they do not.
  /// `uniform_axes` from LaneUniformAxes of the block's positions; q is not read on those axes.
  template <bool kGrad, class DF>
  static HWY_INLINE bool EvalInCell(DF df, const CellCorners& corners, int uniform_axes,
                                    const Positions<DF>& q, VF<DF>& value, VF<DF>* grad) {
    if constexpr (kDims == 3) {
      return GradientInCell<kGrad>(df, corners, uniform_axes, q, value, grad);
    } else {
      return false;
    }
  }

  template <bool kGrad, bool kPeriodic, class DF>
  static HWY_INLINE void Eval(DF df, const FractalPlan& plan, const OctaveLanes<DF>& octave,
                              const Positions<DF>& q, VF<DF>& value, VF<DF>* grad) {
    constexpr int kCorners = 1 << kDims;
    VF<DF> t[kDims];
    VU<DF> keys[kCorners];
    LatticeCorners<kDims, kPeriodic>(df, plan, octave, q, t, keys);
    if constexpr (kDims == 3) {
      EvalCell3<kGrad>(df, t, keys, value, grad);
    } else {
      EvalMultilinear<kDims, kGrad>(df, t, keys, value, grad);
    }
  }
};

}  // namespace texgen::procedural::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // include guard toggle
