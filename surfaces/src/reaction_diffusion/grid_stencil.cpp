// The periodic 5-point stencil fused with the reaction, for every Highway target, and its
// runtime dispatch. No FMA (the same bits on every target and as the scalar formula): every
// product and sum is its own rounded operation, in update_cell()'s order.

#include "reaction_diffusion/rd_targets.h"  // must precede hwy includes

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "reaction_diffusion/grid_stencil.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

#include "reaction_diffusion/grid_stencil.hpp"

HWY_BEFORE_NAMESPACE();
namespace texgen::surfaces::rd::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// The constants of one row broadcast to vectors of tag D.
template <class D>
struct Broadcast {
  using V = hn::Vec<D>;
  V rate, feed, feed_kill, kappa, sigma, rate_nu, da, db, floor_a, floor_b, inverse_mass, dt;
  V one, sixteen, minus_four;
  Broadcast(D d, const StencilConstants& c)
      : rate(hn::Set(d, c.cell.rate)),
        feed(hn::Set(d, c.cell.feed)),
        feed_kill(hn::Set(d, c.cell.feed_kill)),
        kappa(hn::Set(d, c.cell.kappa)),
        sigma(hn::Set(d, c.cell.sigma)),
        rate_nu(hn::Set(d, c.cell.rate_nu)),
        da(hn::Set(d, c.cell.da)),
        db(hn::Set(d, c.cell.db)),
        floor_a(hn::Set(d, c.cell.floor_a)),
        floor_b(hn::Set(d, c.cell.floor_b)),
        inverse_mass(hn::Set(d, c.inverse_mass)),
        dt(hn::Set(d, c.dt)),
        one(hn::Set(d, 1.0)),
        sixteen(hn::Set(d, 16.0)),
        minus_four(hn::Set(d, -4.0)) {}
};

/// reaction_terms<M>() (cell_update.hpp), lane by lane.
template <ReactionModel M, class D, class V = hn::Vec<D>>
HWY_INLINE void Terms(const Broadcast<D>& k, V beta, V a, V b, V& f, V& g) {
  if constexpr (M == ReactionModel::turk) {
    const V ab = hn::Mul(a, b);
    f = hn::Mul(k.rate, hn::Sub(k.sixteen, ab));
    g = hn::Mul(k.rate, hn::Sub(hn::Sub(ab, b), beta));
  } else if constexpr (M == ReactionModel::gray_scott) {
    const V ab2 = hn::Mul(hn::Mul(a, b), b);
    f = hn::Add(hn::Neg(ab2), hn::Mul(k.feed, hn::Sub(k.one, a)));
    g = hn::Sub(ab2, hn::Mul(k.feed_kill, b));
  } else {
    const V a2 = hn::Mul(a, a);
    const V q = hn::Div(a2, hn::Mul(hn::Add(k.one, hn::Mul(k.kappa, a2)), b));
    f = hn::Mul(k.rate, hn::Add(hn::Sub(q, a), k.sigma));
    g = hn::Mul(k.rate_nu, hn::Sub(a2, b));
  }
}

/// max(x, floor) keeping NaN (at_least()).
template <class V>
HWY_INLINE V AtLeast(V x, V floor) {
  return hn::IfThenElse(hn::Lt(x, floor), floor, x);
}

/// The 5-point sum at lane offset i of three rows.
template <class D, class V = hn::Vec<D>>
HWY_INLINE V Laplacian(D d, const Broadcast<D>& k, const double* const* rows, std::size_t i) {
  const V south = hn::LoadU(d, rows[0] + i);
  const V west = hn::LoadU(d, rows[1] + i - 1);
  const V centre = hn::LoadU(d, rows[1] + i);
  const V east = hn::LoadU(d, rows[1] + i + 1);
  const V north = hn::LoadU(d, rows[2] + i);
  return hn::Add(hn::Add(hn::Add(hn::Add(south, west), hn::Mul(k.minus_four, centre)), east),
                 north);
}

/// Cells [i, i + Lanes(d)) of one row.
template <ReactionModel M, class D>
HWY_INLINE void Cells(D d, const Broadcast<D>& k, const StencilRow& row, std::size_t i) {
  using V = hn::Vec<D>;
  const V la = hn::Mul(Laplacian(d, k, row.a, i), k.inverse_mass);
  const V lb = hn::Mul(Laplacian(d, k, row.b, i), k.inverse_mass);
  const V a = hn::LoadU(d, row.a[1] + i);
  const V b = hn::LoadU(d, row.b[1] + i);
  const V beta = M == ReactionModel::turk ? hn::LoadU(d, row.beta + i) : hn::Zero(d);
  V f, g;
  Terms<M>(k, beta, a, b, f, g);
  const V next_a = hn::Add(a, hn::Mul(k.dt, hn::Add(f, hn::Mul(k.da, la))));
  const V next_b = hn::Add(b, hn::Mul(k.dt, hn::Add(g, hn::Mul(k.db, lb))));
  hn::StoreU(AtLeast(next_a, k.floor_a), d, row.out_a + i);
  hn::StoreU(AtLeast(next_b, k.floor_b), d, row.out_b + i);
}

template <ReactionModel M>
void Rows(const StencilConstants& c, const StencilRow* rows, std::size_t count) {
  using D = hn::ScalableTag<double>;
  using D1 = hn::CappedTag<double, 1>;
  const D d;
  const D1 d1;
  const Broadcast<D> k(d, c);
  const Broadcast<D1> k1(d1, c);
  const std::size_t lanes = hn::Lanes(d);
  for (std::size_t r = 0; r < count; ++r) {
    const StencilRow& row = rows[r];
    std::size_t i = 0;
    for (; i + lanes <= row.count; i += lanes) Cells<M>(d, k, row, i);
    for (; i < row.count; ++i) Cells<M>(d1, k1, row, i);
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

}  // namespace texgen::surfaces::rd::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace texgen::surfaces::rd::detail {

HWY_EXPORT(StencilRows);

void stencil_rows(const StencilConstants& constants, const StencilRow* rows, std::size_t count) {
  HWY_DYNAMIC_DISPATCH(StencilRows)(constants, rows, count);
}

}  // namespace texgen::surfaces::rd::detail
#endif  // HWY_ONCE
