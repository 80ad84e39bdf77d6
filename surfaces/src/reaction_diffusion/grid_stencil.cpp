// The periodic 5-point stencil fused with the reaction, for every Highway target, and its
// runtime dispatch. The step is update_cell()'s rearranged (diffusion and the reaction's
// linear terms folded, fused multiply-adds), so it agrees with the scalar kernels to
// rounding. Every fused multiply-add is rounded once on every target (std::fma where the
// target has no instruction for it): the same bits on every target.

#include "reaction_diffusion/rd_targets.h"  // must precede hwy includes

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "reaction_diffusion/grid_stencil.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "reaction_diffusion/grid_stencil.hpp"

HWY_BEFORE_NAMESPACE();
namespace texgen::surfaces::rd::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// The constants of one step broadcast to vectors of tag D. With κ = dt·D/h² per species,
/// a step is u·(1 - 4κ) + κ·(S + W + E + N) + dt·f(u); the terms of dt·f that are linear in
/// u or constant are folded into `keep` and `add`.
template <class D>
struct Broadcast {
  using V = hn::Vec<D>;
  V keep_a, keep_b, kappa_a, kappa_b, add_a, dt_rate, minus_dt_rate;  // folded (see Cells)
  V rate, kappa, sigma, rate_nu, one, dt;                             // Meinhardt's general form
  V floor_a, floor_b;
  Broadcast(D d, const StencilConstants& c) {
    const CellConstants& k = c.cell;
    const double kappa_a0 = c.dt * k.da * c.inverse_mass, kappa_b0 = c.dt * k.db * c.inverse_mass;
    double ka = 1.0 - 4.0 * kappa_a0, kb = 1.0 - 4.0 * kappa_b0, add = 0.0, rate_dt = 0.0;
    switch (c.model) {
      case ReactionModel::gray_scott:  // dt·f = dt·F - dt·F·a - dt·ab², dt·g = dt·ab² - dt·(F+k)·b
        ka -= c.dt * k.feed;
        kb -= c.dt * k.feed_kill;
        add = c.dt * k.feed;
        rate_dt = c.dt;
        break;
      case ReactionModel::turk:  // dt·f = 16·dt·s - dt·s·ab, dt·g = dt·s·ab - dt·s·b - dt·s·β
        kb -= c.dt * k.rate;
        add = 16.0 * c.dt * k.rate;
        rate_dt = c.dt * k.rate;
        break;
      case ReactionModel::meinhardt:
        break;
    }
    keep_a = hn::Set(d, ka), keep_b = hn::Set(d, kb);
    kappa_a = hn::Set(d, kappa_a0), kappa_b = hn::Set(d, kappa_b0);
    add_a = hn::Set(d, add), dt_rate = hn::Set(d, rate_dt), minus_dt_rate = hn::Set(d, -rate_dt);
    rate = hn::Set(d, k.rate), kappa = hn::Set(d, k.kappa), sigma = hn::Set(d, k.sigma);
    rate_nu = hn::Set(d, k.rate_nu), one = hn::Set(d, 1.0), dt = hn::Set(d, c.dt);
    floor_a = hn::Set(d, k.floor_a), floor_b = hn::Set(d, k.floor_b);
  }
};

/// max(x, floor) keeping NaN (at_least()): x86's max returns its second operand unless the
/// first is greater, which is x < floor ? floor : x exactly; elsewhere that select.
template <class V>
HWY_INLINE V AtLeast(V x, V floor) {
#if HWY_TARGET == HWY_SSE4 || HWY_TARGET == HWY_AVX2 || HWY_TARGET == HWY_AVX3
  return hn::Max(floor, x);
#else
  return hn::IfThenElse(hn::Lt(x, floor), floor, x);
#endif
}

/// m·x + a rounded once (fused). Targets with a fused multiply-add instruction use it; the
/// others compute it lane by lane with std::fma (exact, slow): the same bits on every target.
template <class D, class V = hn::Vec<D>>
HWY_INLINE V Fma(D d, V m, V x, V a) {
#if HWY_TARGET == HWY_AVX2 || HWY_TARGET == HWY_AVX3
  (void)d;
  return hn::MulAdd(m, x, a);
#else
  HWY_ALIGN double mm[8], xx[8], aa[8];
  hn::Store(m, d, mm);
  hn::Store(x, d, xx);
  hn::Store(a, d, aa);
  for (std::size_t i = 0; i < hn::Lanes(d); ++i) mm[i] = std::fma(mm[i], xx[i], aa[i]);
  return hn::Load(d, mm);
#endif
}

/// The row's pointers, unaliased.
struct RowPointers {
  const double* HWY_RESTRICT a_south;
  const double* HWY_RESTRICT a_centre;
  const double* HWY_RESTRICT a_north;
  const double* HWY_RESTRICT b_south;
  const double* HWY_RESTRICT b_centre;
  const double* HWY_RESTRICT b_north;
  const double* HWY_RESTRICT beta;
  double* HWY_RESTRICT out_a;
  double* HWY_RESTRICT out_b;
};

/// (S + W) + (E + N) at lane offset i.
template <class D, class V = hn::Vec<D>>
HWY_INLINE V Neighbours(D d, const double* HWY_RESTRICT south, const double* HWY_RESTRICT centre,
                        const double* HWY_RESTRICT north, std::size_t i) {
  const V sw = hn::Add(hn::LoadU(d, south + i), hn::LoadU(d, centre + i - 1));
  const V en = hn::Add(hn::LoadU(d, centre + i + 1), hn::LoadU(d, north + i));
  return hn::Add(sw, en);
}

/// Cells [i, i + Lanes(d)) of one row: fused multiply-adds, 16 vector operations per cell
/// for Gray-Scott and Turk.
template <ReactionModel M, class D>
HWY_INLINE void Cells(D d, const Broadcast<D>& k, const RowPointers& p, std::size_t i) {
  using V = hn::Vec<D>;
  const V a = hn::LoadU(d, p.a_centre + i);
  const V b = hn::LoadU(d, p.b_centre + i);
  const V around_a = Neighbours(d, p.a_south, p.a_centre, p.a_north, i);
  const V around_b = Neighbours(d, p.b_south, p.b_centre, p.b_north, i);
  V next_a, next_b;
  if constexpr (M == ReactionModel::gray_scott) {
    // a·keep_a + dt·F + κa·Σa - dt·ab²,  b·keep_b + κb·Σb + dt·ab²
    const V ab2 = hn::Mul(hn::Mul(a, b), b);
    next_a =
        Fma(d, k.minus_dt_rate, ab2, Fma(d, k.kappa_a, around_a, Fma(d, a, k.keep_a, k.add_a)));
    next_b = Fma(d, k.dt_rate, ab2, Fma(d, k.kappa_b, around_b, hn::Mul(b, k.keep_b)));
  } else if constexpr (M == ReactionModel::turk) {
    // a·keep_a + 16·dt·s + κa·Σa - dt·s·ab,  b·keep_b + κb·Σb + dt·s·ab - dt·s·β
    const V ab = hn::Mul(a, b);
    const V beta = hn::LoadU(d, p.beta + i);
    next_a = Fma(d, k.minus_dt_rate, ab, Fma(d, k.kappa_a, around_a, Fma(d, a, k.keep_a, k.add_a)));
    next_b = Fma(d, k.minus_dt_rate, beta,
                 Fma(d, k.dt_rate, ab, Fma(d, k.kappa_b, around_b, hn::Mul(b, k.keep_b))));
  } else {
    const V a2 = hn::Mul(a, a);
    const V q = hn::Div(a2, hn::Mul(Fma(d, k.kappa, a2, k.one), b));
    const V f = hn::Mul(k.rate, hn::Add(hn::Sub(q, a), k.sigma));
    const V g = hn::Mul(k.rate_nu, hn::Sub(a2, b));
    next_a = Fma(d, k.dt, f, Fma(d, k.kappa_a, around_a, hn::Mul(a, k.keep_a)));
    next_b = Fma(d, k.dt, g, Fma(d, k.kappa_b, around_b, hn::Mul(b, k.keep_b)));
  }
  hn::StoreU(AtLeast(next_a, k.floor_a), d, p.out_a + i);
  hn::StoreU(AtLeast(next_b, k.floor_b), d, p.out_b + i);
}

/// Cells [0, count) of one row. The vectors start where the output row is 64-byte aligned
/// (every row of every buffer is aligned alike at the same column), after one unaligned
/// vector at 0 and before one at count - lanes: cells computed twice get the same value
/// twice (outputs never feed the same call).
template <ReactionModel M, class D, class D1>
HWY_INLINE void Row(D d, const Broadcast<D>& k, D1 d1, const Broadcast<D1>& k1,
                    const RowPointers& p, std::size_t count) {
  const std::size_t lanes = hn::Lanes(d);
  if (count < lanes) {
    for (std::size_t i = 0; i < count; ++i) Cells<M>(d1, k1, p, i);
    return;
  }
  const std::size_t misaligned = reinterpret_cast<std::uintptr_t>(p.out_a) / sizeof(double) % lanes;
  std::size_t i = 0;
  if (misaligned != 0) {
    Cells<M>(d, k, p, 0);
    i = lanes - misaligned;
  }
  for (; i + lanes <= count; i += lanes) Cells<M>(d, k, p, i);
  if (i < count) Cells<M>(d, k, p, count - lanes);
}

template <ReactionModel M>
void Rows(const StencilConstants& c, const StencilRow* rows, std::size_t count) {
  using D = hn::ScalableTag<double>;
  using D1 = hn::CappedTag<double, 1>;
  const D d;
  const D1 d1;
  const Broadcast<D> k(d, c);
  const Broadcast<D1> k1(d1, c);
  for (std::size_t r = 0; r < count; ++r) {
    const StencilRow& row = rows[r];
    const RowPointers p{row.a[0], row.a[1], row.a[2],  row.b[0], row.b[1],
                        row.b[2], row.beta, row.out_a, row.out_b};
    Row<M>(d, k, d1, k1, p, row.count);
  }
}

/// Ring rows: per intermediate step, kSlots slots of a and b, each RingWidth() doubles with
/// column x at kLead + (x - c0) (aligned as the planes are when c0 is a multiple of 8).
std::size_t RingWidth(long width) {
  return static_cast<std::size_t>(kLead + (width + static_cast<long>(kGhosts) + 7) / 8 * 8);
}

template <ReactionModel M>
void Sweep(const StencilConstants& c, const SweepTile& t) {
  using D = hn::ScalableTag<double>;
  using D1 = hn::CappedTag<double, 1>;
  const D d;
  const D1 d1;
  const Broadcast<D> k(d, c);
  const Broadcast<D1> k1(d1, c);
  const long n = static_cast<long>(t.n), T = t.steps;
  const std::size_t width = RingWidth(t.c1 - t.c0);
  // Rows within kGhosts of [0, n): a conditional add, not a division.
  auto wrap = [n](long j) {
    return static_cast<std::size_t>(j < 0 ? j + n : (j >= n ? j - n : j));
  };
  auto first = [&](long level) { return t.r0 - (T - level); };
  // Row g of step `level` (0 = `from`, T = `to`), species 0 = a, 1 = b, at column x.
  auto at = [&](long level, long g, int species, long x) -> double* {
    if (level == 0) return (species == 0 ? t.from_a : t.from_b).row(wrap(g)) + x;
    if (level == T) return (species == 0 ? t.to_a : t.to_b).row(static_cast<std::size_t>(g)) + x;
    const auto slot = static_cast<std::size_t>((g - first(level)) % kSlots);
    const std::size_t row = (static_cast<std::size_t>(level - 1) * kSlots + slot) * 2 +
                            static_cast<std::size_t>(species);
    return t.ring + static_cast<std::ptrdiff_t>(row * width + kLead) + (x - t.c0);
  };
  // Step L computes row g at position g - first(L) + 2 (L - 1): step L - 1 has then just
  // computed row g + 1, and its rows g, g - 1 are still in its ring.
  const long positions = (t.r1 - t.r0) + 2 * (T - 1);
  for (long position = 0; position < positions; ++position) {
    for (long level = 1; level <= T; ++level) {
      const long g = first(level) + position - 2 * (level - 1);
      if (g < first(level) || g >= t.r1 + (T - level)) continue;
      const long x0 = t.c0 - (T - level), x1 = t.c1 + (T - level);
      const RowPointers p{
          at(level - 1, g - 1, 0, x0), at(level - 1, g, 0, x0), at(level - 1, g + 1, 0, x0),
          at(level - 1, g - 1, 1, x0), at(level - 1, g, 1, x0), at(level - 1, g + 1, 1, x0),
          t.beta.row(wrap(g)) + x0,    at(level, g, 0, x0),     at(level, g, 1, x0)};
      Row<M>(d, k, d1, k1, p, static_cast<std::size_t>(x1 - x0));
    }
  }
}

void StencilRows(const StencilConstants& c, const StencilRow* rows, std::size_t count) {
  switch (c.model) {
    case ReactionModel::turk:
      return Rows<ReactionModel::turk>(c, rows, count);
    case ReactionModel::meinhardt:
      return Rows<ReactionModel::meinhardt>(c, rows, count);
    case ReactionModel::gray_scott:
      return Rows<ReactionModel::gray_scott>(c, rows, count);
  }
}

void StencilSweep(const StencilConstants& c, const SweepTile& t) {
  switch (c.model) {
    case ReactionModel::turk:
      return Sweep<ReactionModel::turk>(c, t);
    case ReactionModel::meinhardt:
      return Sweep<ReactionModel::meinhardt>(c, t);
    case ReactionModel::gray_scott:
      return Sweep<ReactionModel::gray_scott>(c, t);
  }
}

}  // namespace texgen::surfaces::rd::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace texgen::surfaces::rd::detail {

HWY_EXPORT(StencilRows);
HWY_EXPORT(StencilSweep);

std::size_t ring_doubles(long width, long steps) {
  return static_cast<std::size_t>(steps - 1) * kSlots * 2 *
         (kLead + static_cast<std::size_t>((width + static_cast<long>(kGhosts) + 7) / 8 * 8));
}

void stencil_sweep(const StencilConstants& constants, const SweepTile& tile) {
  HWY_DYNAMIC_DISPATCH(StencilSweep)(constants, tile);
}

void stencil_rows(const StencilConstants& constants, const StencilRow* rows, std::size_t count) {
  HWY_DYNAMIC_DISPATCH(StencilRows)(constants, rows, count);
}

}  // namespace texgen::surfaces::rd::detail
#endif  // HWY_ONCE
