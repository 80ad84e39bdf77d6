// Internal: fractal sums (none, fBm, turbulence, ridged) with band limiting, and the domain
// warp, over any basis kernel. Per-target header.

#if defined(TEXGEN_NOISE_FRACTAL_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TEXGEN_NOISE_FRACTAL_INL_H_
#undef TEXGEN_NOISE_FRACTAL_INL_H_
#else
#define TEXGEN_NOISE_FRACTAL_INL_H_
#endif

#include <bit>
#include <cstdint>
#include <limits>

#include "noise_octaves-inl.h"
#include "noise_plan.h"
#include "noise_simd-inl.h"

HWY_BEFORE_NAMESPACE();
namespace texgen::procedural::detail::HWY_NAMESPACE {

/// Weight of an octave of frequency f for filter width w: 1 for f w <= kBandFadeStart, 0 for
/// f w >= kBandFadeEnd, smoothstep in between. Depends on w only, so gradients stay exact.
template <class DF>
HWY_INLINE VF<DF> BandWeight(DF df, VF<DF> fw) {
  const auto s = hn::Min(hn::Max(hn::Mul(hn::Sub(fw, hn::Set(df, kBandFadeStart)),
                                         hn::Set(df, 1.0f / (kBandFadeEnd - kBandFadeStart))),
                                 hn::Zero(df)),
                         hn::Set(df, 1.0f));
  const auto smooth = hn::Mul(hn::Mul(s, s), hn::Sub(hn::Set(df, 3.0f), hn::Add(s, s)));
  return hn::Sub(hn::Set(df, 1.0f), smooth);
}

/// One octave's term of the fractal sum from the basis value n: n, |n| or the ridge
/// (offset - |n|)^2, minus the term's mean; `dscale` receives d term / d n.
template <class DF>
HWY_INLINE VF<DF> OctaveTerm(DF df, const FractalPlan& plan, VF<DF> n, VF<DF>& dscale) {
  const auto sign_bit = hn::SignBit(df);
  VF<DF> term = n;
  dscale = hn::Set(df, 1.0f);
  if (plan.kind == Fractal::turbulence) {
    term = hn::Abs(n);
    dscale = hn::Or(dscale, hn::And(n, sign_bit));  // sign(n)
  } else if (plan.kind == Fractal::ridged) {
    const auto ridge = hn::Sub(hn::Set(df, plan.ridge_offset), hn::Abs(n));
    term = hn::Mul(ridge, ridge);
    // d/dn (offset - |n|)^2 = -2 (offset - |n|) sign(n)
    dscale = hn::Xor(hn::Mul(hn::Set(df, -2.0f), ridge), hn::And(n, sign_bit));
  }
  // term - (+0) is term bit for bit (also -0 and NaN): skip it for zero-mean terms.
  if (std::bit_cast<std::uint32_t>(plan.term_mean) == 0u) return term;
  return hn::Sub(term, hn::Set(df, plan.term_mean));
}

/// Whether Basis has the one-cell batch kernel (FindCorners, EvalInCell), and its corner data.
/// kRowAxes: the LaneUniformAxes of a block in a row of a texture on a plane (y and z).
template <class Basis>
struct OneCellTraits {
  static constexpr bool kEnabled = false;
  static constexpr int kRowAxes = -1;
  using Corners = char;
};
template <class Basis>
requires(Basis::kHasOneCellKernel) struct OneCellTraits<Basis> {
  static constexpr bool kEnabled = true;
  static constexpr int kRowAxes = Basis::kRowAxes;
  using Corners = typename Basis::Corners;
};

/// Blocks an octave goes straight to the general kernel after its one-cell kernel declined
/// (scattered points never share cells: this keeps their cost of trying to about a tenth).
inline constexpr int kOneCellRetryAfter = 8;

/// The one-cell kernel's corner data of each octave of one fractal sum, kept from block to
/// block of a batch (neighbouring blocks mostly share the cells of the low octaves), and how
/// many blocks each octave still skips the kernel for.
template <class Basis>
struct OneCellMemory {
  static constexpr int kSlots = OneCellTraits<Basis>::kEnabled ? kMaxOctaves : 1;
  typename OneCellTraits<Basis>::Corners corners[kSlots];
  int skip[kSlots] = {};
  /// Advances whenever lane 0's y or z differs from the previous block's (a new row).
  std::uint64_t row_epoch = 0;
  double row_yz[2] = {std::numeric_limits<double>::quiet_NaN(),
                      std::numeric_limits<double>::quiet_NaN()};
  OneCellMemory() {
    if constexpr (OneCellTraits<Basis>::kEnabled) {
      for (auto& c : corners) Basis::ForgetCorners(c);
    }
  }
};

/// Basis::Eval of one octave at the block's positions p, not inlined: with the one-cell kernel
/// inlined in the octave loop, the general kernel's registers would otherwise crowd out the
/// loop's (the sum and amplitude went to the stack and back every octave). It scales p itself,
/// so no lattice coordinate of the loop has its address taken (and lives on the stack).
template <class Basis, bool kGrad, bool kPeriodic, class DF>
HWY_NOINLINE void EvalOutOfLine(DF df, const FractalPlan& plan, const OctavePlan& octave,
                                const Positions<DF>& p, VF<DF>& value, VF<DF>* grad) {
  const DD<DF> dd;
  const auto frequency = hn::Set(dd, octave.frequency);
  Positions<DF> q;
  TEXGEN_NOISE_UNROLL
  for (int a = 0; a < Basis::kDimensions; ++a) {
    q.lo[a] = hn::Mul(p.lo[a], frequency);
    q.hi[a] = hn::Mul(p.hi[a], frequency);
  }
  Basis::template Eval<kGrad, kPeriodic>(df, plan, BroadcastOctave<kPeriodic>(df, plan, octave), q,
                                         value, grad);
}

/// One memory for the main sum and one per warp axis.
template <class Basis>
struct NoiseMemory {
  OneCellMemory<Basis> main;
  OneCellMemory<Basis> warp[4];
};

/// Adds one octave's term of basis value n (and gradient dn) to the fractal sum, where `active`
/// (when band_limited) and with its amplitude.
template <int kDims, bool kGrad, class DF>
HWY_INLINE void AddOctave(DF df, const FractalPlan& plan, const OctavePlan& octave,
                          VF<DF> amplitude, VF<DF> n, const VF<DF>* dn, bool band_limited,
                          hn::Mask<DF> active, VF<DF>& sum, VF<DF>* gsum) {
  VF<DF> dscale;
  const auto contribution = hn::Mul(amplitude, OctaveTerm(df, plan, n, dscale));
  // Without a footprint every lane is active: skip the selects (same bits).
  sum = band_limited ? hn::IfThenElse(active, hn::Add(sum, contribution), sum)
                     : hn::Add(sum, contribution);
  if constexpr (kGrad) {
    const auto factor = hn::Mul(hn::Mul(amplitude, hn::Set(df, octave.frequency_f)), dscale);
    TEXGEN_NOISE_UNROLL
    for (int a = 0; a < kDims; ++a) {
      const auto added = hn::Add(gsum[a], hn::Mul(factor, dn[a]));
      gsum[a] = band_limited ? hn::IfThenElse(active, added, gsum[a]) : added;
    }
  } else {
    (void)dn, (void)gsum;
  }
}

/// The fractal sum's value (and gradient) from its sums of octave terms.
template <int kDims, bool kGrad, class DF>
HWY_INLINE void FinishFractalSum(DF df, const FractalPlan& plan, VF<DF> sum, const VF<DF>* gsum,
                                 VF<DF>& value, VF<DF>* grad) {
  const auto norm = hn::Set(df, plan.normalisation);
  value = hn::Mul(hn::Add(sum, hn::Set(df, plan.mean_total)), norm);
  if constexpr (kGrad) {
    TEXGEN_NOISE_UNROLL
    for (int a = 0; a < kDims; ++a) grad[a] = hn::Mul(gsum[a], norm);
  } else {
    (void)gsum, (void)grad;
  }
}

/// Advances memory's row epoch when lane 0's y or z (p0) differs from the previous block's.
template <class Basis>
HWY_INLINE void TrackRow(const double* p0, OneCellMemory<Basis>& memory) {
  if (!(p0[1] == memory.row_yz[0] && p0[2] == memory.row_yz[1])) {
    ++memory.row_epoch;
    memory.row_yz[0] = p0[1];
    memory.row_yz[1] = p0[2];
  }
}

/// FractalSum of a block in a row of a texture (kPlain, y and z lane-uniform: the one-cell
/// kernel's best case), in one loop over the octaves compiled for it: each octave finds its
/// cell and evaluates at once. The same bits as FractalSum.
template <class Basis, bool kGrad, class DF>
HWY_INLINE void FractalSumOfRow(DF df, const FractalPlan& plan, const Positions<DF>& p,
                                OneCellMemory<Basis>& memory, VF<DF>& value, VF<DF>* grad) {
  constexpr int kDims = Basis::kDimensions;
  constexpr int kRow = OneCellTraits<Basis>::kRowAxes;
  const DD<DF> dd;
  double p0[kDims];
  for (int a = 0; a < kDims; ++a) p0[a] = hn::GetLane(p.lo[a]);
  TrackRow(p0, memory);
  auto sum = hn::Zero(df);
  VF<DF> gsum[kDims];
  TEXGEN_NOISE_UNROLL
  for (int a = 0; a < kDims; ++a) gsum[a] = hn::Zero(df);
  for (int k = 0; k < plan.octave_count; ++k) {
    const OctavePlan& octave = plan.octaves[static_cast<std::size_t>(k)];
    VF<DF> n = hn::Zero(df);
    VF<DF> dn[kDims];
    bool evaluated = false;
    if (memory.skip[k] > 0) {
      --memory.skip[k];
    } else {
      Basis::template FindCorners<kGrad>(p0, octave.frequency, octave.key, kRow, memory.row_epoch,
                                         memory.corners[k]);
      // Only x is read (the lane-uniform axes are not).
      const auto frequency = hn::Set(dd, octave.frequency);
      Positions<DF> q;
      TEXGEN_NOISE_UNROLL
      for (int a = 0; a < kDims; ++a) q.lo[a] = q.hi[a] = hn::Zero(dd);
      q.lo[0] = hn::Mul(p.lo[0], frequency);
      q.hi[0] = hn::Mul(p.hi[0], frequency);
      evaluated = Basis::template EvalInCell<kGrad>(df, memory.corners[k], kRow, q, n, dn);
      if (!evaluated) memory.skip[k] = kOneCellRetryAfter;
    }
    if (!evaluated) EvalOutOfLine<Basis, kGrad, false>(df, plan, octave, p, n, dn);
    AddOctave<kDims, kGrad>(df, plan, octave, hn::Set(df, octave.amplitude), n, dn, false,
                            hn::FirstN(df, hn::Lanes(df)), sum, gsum);
  }
  FinishFractalSum<kDims, kGrad>(df, plan, sum, gsum, value, grad);
}

/// One fractal sum of Basis at positions p (position units). Octaves faded out by the
/// footprint contribute the mean of their term; octaves whose weight is 0 in every lane are
/// skipped (frequencies grow, so all later ones are skipped too). Every lane's bits depend on
/// that lane only. kPlain: known at compile time that there is no footprint and no axis wraps
/// (the common case, compiled without those branches).
template <class Basis, bool kGrad, bool kPlain, class DF>
HWY_INLINE void FractalSum(DF df, const FractalPlan& plan, const Positions<DF>& p, VF<DF> footprint,
                           bool band_limited_at_run_time, OneCellMemory<Basis>& memory,
                           VF<DF>& value, VF<DF>* grad) {
  constexpr int kDims = Basis::kDimensions;
  const bool band_limited = !kPlain && band_limited_at_run_time;
  const DD<DF> dd;
  auto sum = hn::Zero(df);
  VF<DF> gsum[kDims];
  TEXGEN_NOISE_UNROLL
  for (int a = 0; a < kDims; ++a) gsum[a] = hn::Zero(df);

  // Blocks whose lanes share a lattice cell skip the per-lane hashing (the same bits). Their
  // cells are found for every octave first, in scalar code, so the vector work never waits.
  using OneCell = OneCellTraits<Basis>;
  auto& corners = memory.corners;
  bool one_cell = false;
  int uniform_axes = 0;
  if constexpr (OneCell::kEnabled) {
    one_cell = kPlain || !plan.periodic;
    if (one_cell) {
      uniform_axes = LaneUniformAxes(df, p);
      if (kPlain && uniform_axes == OneCell::kRowAxes) {
        return FractalSumOfRow<Basis, kGrad>(df, plan, p, memory, value, grad);
      }
      double p0[kDims];
      for (int a = 0; a < kDims; ++a) p0[a] = hn::GetLane(p.lo[a]);
      TrackRow(p0, memory);
      for (int k = 0; k < plan.octave_count; ++k) {
        if (memory.skip[k] > 0) continue;
        const OctavePlan& octave = plan.octaves[static_cast<std::size_t>(k)];
        Basis::template FindCorners<kGrad>(p0, octave.frequency, octave.key, uniform_axes,
                                           memory.row_epoch, corners[k]);
      }
    }
  }

  for (int k = 0; k < plan.octave_count; ++k) {
    const OctavePlan& octave = plan.octaves[static_cast<std::size_t>(k)];
    auto amplitude = hn::Set(df, octave.amplitude);
    auto active = hn::FirstN(df, hn::Lanes(df));
    if (band_limited) {
      const auto fw = hn::Mul(footprint, hn::Set(df, octave.frequency_f));
      if (hn::AllTrue(df, hn::Ge(fw, hn::Set(df, kBandFadeEnd)))) break;
      const auto weight = BandWeight(df, fw);
      amplitude = hn::Mul(amplitude, weight);
      active = hn::Gt(weight, hn::Zero(df));
    }
    // Lattice coordinates, of the axes the one-cell kernel reads (not the lane-uniform ones).
    Positions<DF> q;
    const auto frequency = hn::Set(dd, octave.frequency);
    TEXGEN_NOISE_UNROLL
    for (int a = 0; a < kDims; ++a) {
      const bool unread = OneCell::kEnabled && (uniform_axes & (1 << a));
      q.lo[a] = unread ? hn::Zero(dd) : hn::Mul(p.lo[a], frequency);
      q.hi[a] = unread ? hn::Zero(dd) : hn::Mul(p.hi[a], frequency);
    }
    VF<DF> n = hn::Zero(df);
    VF<DF> dn[kDims];
    bool evaluated = false;
    if constexpr (OneCell::kEnabled) {
      if (one_cell && memory.skip[k] > 0) {
        --memory.skip[k];
      } else if (one_cell) {
        evaluated = Basis::template EvalInCell<kGrad>(df, corners[k], uniform_axes, q, n, dn);
        if (!evaluated) memory.skip[k] = kOneCellRetryAfter;
      }
    }
    if (!evaluated) {
      if constexpr (OneCell::kEnabled) {
        EvalOutOfLine<Basis, kGrad, !kPlain>(df, plan, octave, p, n, dn);
      } else {
        Basis::template Eval<kGrad, !kPlain>(df, plan, BroadcastOctave<!kPlain>(df, plan, octave),
                                             q, n, dn);
      }
    }

    AddOctave<kDims, kGrad>(df, plan, octave, amplitude, n, dn, band_limited, active, sum, gsum);
  }
  FinishFractalSum<kDims, kGrad>(df, plan, sum, gsum, value, grad);
}

/// The whole noise: optional domain warp p' = p + a W(p), then the fractal sum at p'.
/// Gradient by the chain rule: grad = (I + a J_W)^T grad f(p').
template <class Basis, bool kGrad, bool kPlain, class DF>
HWY_INLINE void EvaluateNoise(DF df, const NoisePlan& plan, const Positions<DF>& p,
                              VF<DF> footprint, bool band_limited, NoiseMemory<Basis>& memory,
                              VF<DF>& value, VF<DF>* grad) {
  constexpr int kDims = Basis::kDimensions;
  if (!plan.warped) {
    FractalSum<Basis, kGrad, kPlain>(df, plan.main, p, footprint, band_limited, memory.main, value,
                                     grad);
    return;
  }
  const DD<DF> dd;
  VF<DF> jacobian[kDims][kDims];
  const auto amplitude = hn::Set(dd, plan.warp_amplitude);
  Positions<DF> warped = p;
  TEXGEN_NOISE_UNROLL
  for (int i = 0; i < kDims; ++i) {
    VF<DF> w;
    FractalSum<Basis, kGrad, kPlain>(df, plan.warp[static_cast<std::size_t>(i)], p, footprint,
                                     band_limited, memory.warp[i], w, jacobian[i]);
    warped.lo[i] = hn::Add(p.lo[i], hn::Mul(amplitude, PromoteLower(df, w)));
    warped.hi[i] = hn::Add(p.hi[i], hn::Mul(amplitude, PromoteUpper(df, w)));
  }
  VF<DF> g[kDims];
  FractalSum<Basis, kGrad, kPlain>(df, plan.main, warped, footprint, band_limited, memory.main,
                                   value, g);
  if constexpr (kGrad) {
    const auto a = hn::Set(df, plan.warp_amplitude_f);
    TEXGEN_NOISE_UNROLL
    for (int j = 0; j < kDims; ++j) {
      auto chain = hn::Mul(g[0], jacobian[0][j]);
      TEXGEN_NOISE_UNROLL
      for (int i = 1; i < kDims; ++i) chain = hn::Add(chain, hn::Mul(g[i], jacobian[i][j]));
      grad[j] = hn::Add(g[j], hn::Mul(a, chain));
    }
  }
}

}  // namespace texgen::procedural::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // include guard toggle
