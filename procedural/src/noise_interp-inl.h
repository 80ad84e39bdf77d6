// Internal: multilinear blending of 2^D lattice-corner values, with the derivatives along
// each blend parameter. Corner index bit a is axis a. Per-target header.

#if defined(TEXGEN_NOISE_INTERP_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TEXGEN_NOISE_INTERP_INL_H_
#undef TEXGEN_NOISE_INTERP_INL_H_
#else
#define TEXGEN_NOISE_INTERP_INL_H_
#endif

#include "noise_simd-inl.h"

HWY_BEFORE_NAMESPACE();
namespace texgen::procedural::detail::HWY_NAMESPACE {

/// Blends corners c[0 .. 2^(kDims-kFirst)) along axes kFirst..kDims-1 (in that order) with
/// parameters t[axis]. Overwrites c.
template <int kDims, int kFirst = 0, class V>
HWY_INLINE V Multilinear(V* c, const V* t) {
  int n = 1 << (kDims - kFirst);
  TEXGEN_NOISE_UNROLL
  for (int a = kFirst; a < kDims; ++a) {
    n >>= 1;
    TEXGEN_NOISE_UNROLL
    for (int j = 0; j < n; ++j) c[j] = Lerp(c[2 * j], c[2 * j + 1], t[a]);
  }
  return c[0];
}

/// The same blend (bit-identical value) plus d(value)/d(t[a]) for every axis in `dt`.
template <int kDims, class V>
HWY_INLINE V MultilinearWithDerivatives(V* c, const V* t, V* dt) {
  int n = 1 << kDims;
  TEXGEN_NOISE_UNROLL
  for (int a = 0; a < kDims; ++a) {
    n >>= 1;
    V diff[8];
    TEXGEN_NOISE_UNROLL
    for (int j = 0; j < n; ++j) diff[j] = hn::Sub(c[2 * j + 1], c[2 * j]);
    TEXGEN_NOISE_UNROLL
    for (int j = 0; j < n; ++j) c[j] = hn::Add(c[2 * j], hn::Mul(t[a], diff[j]));
    // Reduce the differences over the axes not yet blended.
    int m = n;
    TEXGEN_NOISE_UNROLL
    for (int b = a + 1; b < kDims; ++b) {
      m >>= 1;
      TEXGEN_NOISE_UNROLL
      for (int j = 0; j < m; ++j) diff[j] = Lerp(diff[2 * j], diff[2 * j + 1], t[b]);
    }
    dt[a] = diff[0];
  }
  return c[0];
}

}  // namespace texgen::procedural::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // include guard toggle
