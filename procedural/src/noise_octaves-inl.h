// Internal: the per-octave constants a basis kernel reads, as vectors: the same octave in every
// lane (batch: N points, one octave at a time) or octave first + k in lane k (single point:
// several octaves of one point at once). Per-target header.

#if defined(TEXGEN_NOISE_OCTAVES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TEXGEN_NOISE_OCTAVES_INL_H_
#undef TEXGEN_NOISE_OCTAVES_INL_H_
#else
#define TEXGEN_NOISE_OCTAVES_INL_H_
#endif

#include "noise_plan.h"
#include "noise_simd-inl.h"

HWY_BEFORE_NAMESPACE();
namespace texgen::procedural::detail::HWY_NAMESPACE {

/// Hash key and lattice periods of the octave(s) in each lane. Periods are only filled on the
/// axes of FractalPlan::periodic_axis.
template <class DF>
struct OctaveLanes {
  VU<DF> key;  ///< seed key, added to axis 0's lattice key
  VD<DF> period_lo[4], period_hi[4];
  VD<DF> inv_period_lo[4], inv_period_hi[4];
};

/// Octave `octave` of `plan` in every lane (periods only when kPeriodic).
template <bool kPeriodic, class DF>
HWY_INLINE OctaveLanes<DF> BroadcastOctave(DF df, const FractalPlan& plan,
                                           const OctavePlan& octave) {
  const DD<DF> dd;
  (void)df;
  OctaveLanes<DF> out;
  out.key = hn::Set(DU<DF>(), octave.key);
  if (!kPeriodic) return out;
  for (std::size_t a = 0; a < 4; ++a) {
    if (!plan.periodic_axis[a]) continue;
    out.period_lo[a] = out.period_hi[a] = hn::Set(dd, octave.period[a]);
    out.inv_period_lo[a] = out.inv_period_hi[a] = hn::Set(dd, octave.inv_period[a]);
  }
  return out;
}

/// Octave first + k of `plan` in lane k (first + Lanes(df) <= kOctaveSlots).
template <class DF>
HWY_INLINE OctaveLanes<DF> LoadOctaves(DF df, const FractalPlan& plan, int first) {
  const DD<DF> dd;
  const auto lo = static_cast<std::size_t>(first);
  const std::size_t hi = lo + hn::Lanes(df) / 2;  // the SCALAR target's halves are one lane
  const OctaveColumns& c = plan.columns;
  OctaveLanes<DF> out;
  out.key = hn::LoadU(DU<DF>(), c.key.data() + lo);
  for (std::size_t a = 0; a < 4; ++a) {
    if (!plan.periodic_axis[a]) continue;
    out.period_lo[a] = hn::LoadU(dd, c.period[a].data() + lo);
    out.period_hi[a] = hn::LoadU(dd, c.period[a].data() + hi);
    out.inv_period_lo[a] = hn::LoadU(dd, c.inv_period[a].data() + lo);
    out.inv_period_hi[a] = hn::LoadU(dd, c.inv_period[a].data() + hi);
  }
  return out;
}

}  // namespace texgen::procedural::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // include guard toggle
