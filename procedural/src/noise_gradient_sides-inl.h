// Internal: the blend of 3D gradient noise, y and z first and x last. Each x side of the cell
// (the four corners with x bit i) blends the y-z parts of its corner dots, C_i, and the x
// components of its gradients, K_i, over y and z; the side's value at x offset o_i is then
// A_i = K_i o_i + C_i, and the noise is lerp(A_0, A_1, fade(x)). This is Perlin's trilinear
// blend of the dots, regrouped: when every lane of a block shares the cell and its y and z (a
// row of a texture on a plane), the side blends are the same for all lanes and are computed
// once, in scalar code, with the same operations (so the same bits) as the vector kernels.
// The templates take float scalars and Highway vectors alike. Per-target header.

#if defined(TEXGEN_NOISE_GRADIENT_SIDES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TEXGEN_NOISE_GRADIENT_SIDES_INL_H_
#undef TEXGEN_NOISE_GRADIENT_SIDES_INL_H_
#else
#define TEXGEN_NOISE_GRADIENT_SIDES_INL_H_
#endif

#include "noise_simd-inl.h"

HWY_BEFORE_NAMESPACE();
namespace texgen::procedural::detail::HWY_NAMESPACE {

/// a + t (b - a), in that order (Lerp's operations, for scalars and vectors).
template <class V>
HWY_INLINE V LerpOf(V a, V b, V t) {
  return a + t * (b - a);
}

/// FadeDerivative of one number, with the same operations in the same order.
inline float FadeDerivativeOf(float t) {
  const float s = t - 1.0f;
  return 30.0f * ((t * t) * (s * s));
}

/// One x side's y-z blends: K (x gradient components) and C (y-z parts of the dots), and, for
/// the gradient, their derivatives along y (ky, cy) and z (kz, cz) in lattice units.
template <class V>
struct GradientSide {
  V k, c;
  V ky, cy, kz, cz;
};

/// The y-z blends of one x side from its four corners, j = y bit + 2 z bit: e[j] the y-z part
/// of the dot (gy oy + gz oz), g*[j] the gradient's components; s* the fades of the y and z
/// fractions and ds* their derivatives (used when kGrad).
template <bool kGrad, class V>
HWY_INLINE GradientSide<V> BlendSide(const V* e, const V* gx, const V* gy, const V* gz, V sy, V sz,
                                     V dsy, V dsz) {
  GradientSide<V> side;
  const V c_low = LerpOf(e[0], e[1], sy);
  const V c_high = LerpOf(e[2], e[3], sy);
  const V k_low = LerpOf(gx[0], gx[1], sy);
  const V k_high = LerpOf(gx[2], gx[3], sy);
  side.c = LerpOf(c_low, c_high, sz);
  side.k = LerpOf(k_low, k_high, sz);
  if constexpr (kGrad) {
    const V cy_low = LerpOf(gy[0], gy[1], sy) + dsy * (e[1] - e[0]);
    const V cy_high = LerpOf(gy[2], gy[3], sy) + dsy * (e[3] - e[2]);
    side.cy = LerpOf(cy_low, cy_high, sz);
    side.cz =
        LerpOf(LerpOf(gz[0], gz[1], sy), LerpOf(gz[2], gz[3], sy), sz) + dsz * (c_high - c_low);
    side.ky = dsy * LerpOf(gx[1] - gx[0], gx[3] - gx[2], sz);
    side.kz = dsz * (k_high - k_low);
  } else {
    (void)gy, (void)gz, (void)dsy, (void)dsz;
  }
  return side;
}

/// The noise (and its lattice-coordinate gradient when kGrad) from the two x sides at x
/// fraction t: offsets t and t - 1, fade sx.
template <bool kGrad, class DF>
HWY_INLINE void CombineSides(DF df, const GradientSide<VF<DF>>& low,
                             const GradientSide<VF<DF>>& high, VF<DF> t, VF<DF> t_minus_one,
                             VF<DF> sx, VF<DF>& value, VF<DF>* grad) {
  const auto a_low = low.k * t + low.c;
  const auto a_high = high.k * t_minus_one + high.c;
  value = LerpOf(a_low, a_high, sx);
  if constexpr (kGrad) {
    grad[0] = LerpOf(low.k, high.k, sx) + FadeDerivative(df, t) * (a_high - a_low);
    grad[1] = LerpOf(low.ky * t + low.cy, high.ky * t_minus_one + high.cy, sx);
    grad[2] = LerpOf(low.kz * t + low.cz, high.kz * t_minus_one + high.cz, sx);
  } else {
    (void)df, (void)grad;
  }
}

/// The noise (and gradient) of 3D corner data in corner order (bit a: the upper face on axis
/// a): e the y-z parts of the dots, g[axis] the gradients' components; t the fractions, fade
/// their fades.
template <bool kGrad, class DF>
HWY_INLINE void BlendCorners3(DF df, const VF<DF>* e, const VF<DF> (*g)[8], const VF<DF>* t,
                              const VF<DF>* fade, VF<DF>& value, VF<DF>* grad) {
  VF<DF> dsy = fade[1], dsz = fade[2];
  if constexpr (kGrad) {
    dsy = FadeDerivative(df, t[1]);
    dsz = FadeDerivative(df, t[2]);
  }
  GradientSide<VF<DF>> side[2];
  TEXGEN_NOISE_UNROLL
  for (int i = 0; i < 2; ++i) {
    VF<DF> es[4], gx[4], gy[4], gz[4];
    TEXGEN_NOISE_UNROLL
    for (int j = 0; j < 4; ++j) {
      es[j] = e[i + 2 * j];
      gx[j] = g[0][i + 2 * j];
      gy[j] = g[1][i + 2 * j];
      gz[j] = g[2][i + 2 * j];
    }
    side[i] = BlendSide<kGrad>(es, gx, gy, gz, fade[1], fade[2], dsy, dsz);
  }
  CombineSides<kGrad>(df, side[0], side[1], t[0], hn::Sub(t[0], hn::Set(df, 1.0f)), fade[0], value,
                      grad);
}

/// A GradientSide of scalars, broadcast to every lane (the derivatives when kGrad).
template <bool kGrad, class DF>
HWY_INLINE GradientSide<VF<DF>> BroadcastSide(DF df, const GradientSide<float>& s) {
  GradientSide<VF<DF>> v;
  v.k = hn::Set(df, s.k);
  v.c = hn::Set(df, s.c);
  v.ky = v.cy = v.kz = v.cz = v.k;
  if constexpr (kGrad) {
    v.ky = hn::Set(df, s.ky);
    v.cy = hn::Set(df, s.cy);
    v.kz = hn::Set(df, s.kz);
    v.cz = hn::Set(df, s.cz);
  }
  return v;
}

}  // namespace texgen::procedural::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // include guard toggle
