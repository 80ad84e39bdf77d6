// Internal: splits lattice coordinates (double) into a float fraction and 32-bit hash keys of
// the two surrounding 64-bit lattice indices, wrapping the index first when periodic.
// Per-target header.

#if defined(TEXGEN_NOISE_LATTICE_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TEXGEN_NOISE_LATTICE_INL_H_
#undef TEXGEN_NOISE_LATTICE_INL_H_
#else
#define TEXGEN_NOISE_LATTICE_INL_H_
#endif

#include "noise_octaves-inl.h"
#include "noise_plan.h"
#include "noise_simd-inl.h"

HWY_BEFORE_NAMESPACE();
namespace texgen::procedural::detail::HWY_NAMESPACE {

/// One axis of a lattice cell: where the point lies in it and the keys of its two faces.
template <class DF>
struct AxisCell {
  VF<DF> t;   ///< fraction in [0, 1]
  VU<DF> k0;  ///< key of the lower lattice index X
  VU<DF> k1;  ///< key of X + 1 (wrapped when periodic)
};

/// (1.5 * 2^52): adding it to an integer F with |F| < 2^51 leaves F's two's complement in the
/// low 52 bits of the double.
inline constexpr double kMagic = 6755399441055744.0;

/// Low and high 32-bit words of the integers `f_lo` / `f_hi` (exact integers, |F| < 2^51);
/// the high word is offset by kMagicHighWord (cancelled in the octave key).
template <class DF>
HWY_INLINE void IndexWords(DF df, VD<DF> f_lo, VD<DF> f_hi, VU<DF>& low, VU<DF>& high) {
  const DD<DF> dd;
  SplitWords(df, hn::Add(f_lo, hn::Set(dd, kMagic)), hn::Add(f_hi, hn::Set(dd, kMagic)), low, high);
}

/// key(X) = lo32(X) * P_low + hi32(X) * P_high + base (mod 2^32).
template <class DF>
HWY_INLINE VU<DF> KeyOf(DF df, VU<DF> low, VU<DF> high, std::uint32_t prime_low,
                        std::uint32_t prime_high, VU<DF> base) {
  const DU<DF> du;
  (void)df;
  return hn::Add(
      hn::Add(hn::Mul(low, hn::Set(du, prime_low)), hn::Mul(high, hn::Set(du, prime_high))), base);
}

/// The base key of lattice axis `axis`: the octave's seed key on axis 0, else 0.
template <class DF>
HWY_INLINE VU<DF> AxisBase(DF df, const OctaveLanes<DF>& octave, int axis) {
  (void)df;
  return axis == 0 ? octave.key : hn::Zero(DU<DF>());
}

/// key(X + 1) from key(X) and lo32(X): + P_low, + P_high when the low word carries into the
/// high word.
template <class DF>
HWY_INLINE VU<DF> NextKey(DF df, VU<DF> key, VU<DF> low, std::uint32_t prime_low,
                          std::uint32_t prime_high) {
  const DU<DF> du;
  (void)df;
  const auto carry = hn::Eq(low, hn::Set(du, 0xFFFFFFFFu));
#if HWY_TARGET <= HWY_AVX3
  // One masked add with AVX-512 mask registers.
  const auto next = hn::Add(key, hn::Set(du, prime_low));
  return hn::IfThenElse(carry, hn::Add(next, hn::Set(du, prime_high)), next);
#else
  // Without mask registers a select of two constants and one add is shorter.
  return hn::Add(
      key, hn::IfThenElse(carry, hn::Set(du, prime_low + prime_high), hn::Set(du, prime_low)));
#endif
}

/// Wraps exact integers into [0, p) (inv_p = 1 / p, rounded).
template <class DF>
HWY_INLINE VD<DF> WrapIndex(DF df, VD<DF> f, VD<DF> p, VD<DF> inv_p) {
  const DD<DF> dd;
  (void)df;
  auto r = hn::Sub(f, hn::Mul(p, hn::Floor(hn::Mul(f, inv_p))));
  // 1/period is rounded: the quotient may be one off, never more.
  r = hn::IfThenElse(hn::Lt(r, hn::Zero(dd)), hn::Add(r, p), r);
  r = hn::IfThenElse(hn::Ge(r, p), hn::Sub(r, p), r);
  return r;
}

/// Splits lattice coordinate q (= position * frequency) of one axis; `periodic`: the axis
/// wraps with the octave's period.
template <class DF>
HWY_INLINE AxisCell<DF> SplitAxis(DF df, VD<DF> q_lo, VD<DF> q_hi, int axis, bool periodic,
                                  const OctaveLanes<DF>& octave) {
  const DD<DF> dd;
  const auto a = static_cast<std::size_t>(axis);
  const VU<DF> base = AxisBase(df, octave, axis);
  const std::uint32_t prime_low = kPrimeLow[a];
  const std::uint32_t prime_high = kPrimeHigh[a];
  const auto f_lo = FloorExact(q_lo);
  const auto f_hi = FloorExact(q_hi);
  AxisCell<DF> cell;
  // q - floor(q) is exact in double; only the conversion to float rounds.
  cell.t = DemoteHalves(df, hn::Sub(q_lo, f_lo), hn::Sub(q_hi, f_hi));
  if (!periodic) {
    VU<DF> low, high;
    IndexWords(df, f_lo, f_hi, low, high);
    cell.k0 = KeyOf(df, low, high, prime_low, prime_high, base);
    cell.k1 = NextKey(df, cell.k0, low, prime_low, prime_high);
    return cell;
  }
  const auto p_lo = octave.period_lo[a];
  const auto p_hi = octave.period_hi[a];
  const auto w_lo = WrapIndex(df, f_lo, p_lo, octave.inv_period_lo[a]);
  const auto w_hi = WrapIndex(df, f_hi, p_hi, octave.inv_period_hi[a]);
  const auto one = hn::Set(dd, 1.0);
  auto n_lo = hn::Add(w_lo, one);
  auto n_hi = hn::Add(w_hi, one);
  n_lo = hn::IfThenElse(hn::Ge(n_lo, p_lo), hn::Zero(dd), n_lo);
  n_hi = hn::IfThenElse(hn::Ge(n_hi, p_hi), hn::Zero(dd), n_hi);
  VU<DF> low, high;
  IndexWords(df, w_lo, w_hi, low, high);
  cell.k0 = KeyOf(df, low, high, prime_low, prime_high, base);
  IndexWords(df, n_lo, n_hi, low, high);
  cell.k1 = KeyOf(df, low, high, prime_low, prime_high, base);
  return cell;
}

/// Final corner hash: top bits are well mixed; callers take gradients/values from them.
template <class DF>
HWY_INLINE VU<DF> MixCorner(DF df, VU<DF> key) {
  (void)df;
  return hn::Mul(key, hn::Set(DU<DF>(), kHashMultiplier));
}

}  // namespace texgen::procedural::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // include guard toggle
