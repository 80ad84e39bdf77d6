// The sliced-ELL explicit step for every Highway target, and its runtime dispatch. A row's
// sum Σ w·u_j + d·u_i runs over (a, b) pairs (one 16-byte load per neighbour, a GCC vector
// extension); the slice's reaction and update run in vectors of the target, in
// update_cell()'s order with each product and sum its own rounded operation: the same bits
// on every target.

#include "reaction_diffusion/rd_targets.h"  // must precede hwy includes

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "reaction_diffusion/mesh_ell_kernel.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

#include "reaction_diffusion/mesh_ell_kernel.hpp"

#ifndef TEXGEN_RD_PAIR_DEFINED
#define TEXGEN_RD_PAIR_DEFINED
namespace texgen::surfaces::rd::detail {
/// (a, b) of one cell: two doubles in one 16-byte register.
typedef double Pair __attribute__((vector_size(16)));
}  // namespace texgen::surfaces::rd::detail
#endif

HWY_BEFORE_NAMESPACE();
namespace texgen::surfaces::rd::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// at_least() lane by lane: x86's max returns its second operand unless the first is
/// greater, which is x < floor ? floor : x exactly; elsewhere that select.
template <class V>
HWY_INLINE V AtLeast(V x, V floor) {
#if HWY_TARGET == HWY_SSE4 || HWY_TARGET == HWY_AVX2 || HWY_TARGET == HWY_AVX3
  return hn::Max(floor, x);
#else
  return hn::IfThenElse(hn::Lt(x, floor), floor, x);
#endif
}

/// The sums Σ weight[k]·(a, b)[column[k]] + diagonal·(a, b)_row of a slice's rows, each
/// over its entries in order, as pairs into `sums` (a₀, b₀, a₁, b₁, ...). column[k] is the
/// offset of the cell's a in the state (2 × its index: scaled addressing, no shift per
/// entry). W fixed (unrolled) or 0 (= the slice's width).
template <int W>
HWY_INLINE void SliceSums(const EllMatrix& m, const EllStep& s, std::size_t slice,
                          double* HWY_RESTRICT sums) {
  const int width = m.width[slice];
  const int* column = m.column + m.slice_start[slice];
  const double* weight = m.weight + m.slice_start[slice];
  const double* diagonal = m.diagonal + slice * kEllSlice;
  auto* out = reinterpret_cast<Pair*>(sums);
  const auto* own = reinterpret_cast<const Pair*>(s.from) + slice * kEllSlice;
  const std::size_t w = static_cast<std::size_t>(width);
  for (std::size_t r = 0; r < kEllSlice; r += 4, column += 4 * w, weight += 4 * w) {
    // Four rows' chains of additions interleaved: they overlap in the pipeline.
    auto at = [&](int offset) { return *reinterpret_cast<const Pair*>(s.from + offset); };
    Pair s0 = {0.0, 0.0}, s1 = s0, s2 = s0, s3 = s0;
    const int entries = W > 0 ? W : width;
#pragma GCC unroll 16
    for (int k = 0; k < entries; ++k) {
      s0 = s0 + weight[k] * at(column[k]);
      s1 = s1 + weight[w + k] * at(column[w + k]);
      s2 = s2 + weight[2 * w + k] * at(column[2 * w + k]);
      s3 = s3 + weight[3 * w + k] * at(column[3 * w + k]);
    }
    out[r] = s0 + diagonal[r] * own[r];
    out[r + 1] = s1 + diagonal[r + 1] * own[r + 1];
    out[r + 2] = s2 + diagonal[r + 2] * own[r + 2];
    out[r + 3] = s3 + diagonal[r + 3] * own[r + 3];
  }
}

/// The reaction and update of a slice's rows from their sums.
template <ReactionModel M>
HWY_INLINE void SliceUpdate(const EllStep& s, std::size_t slice, const double* HWY_RESTRICT sums) {
  using D = hn::CappedTag<double, kEllSlice>;
  using V = hn::Vec<D>;
  const D d;
  const std::size_t lanes = hn::Lanes(d);
  const CellConstants& c = s.cell;
  const V rate = hn::Set(d, c.rate), dt = hn::Set(d, s.dt);
  const V da = hn::Set(d, c.da), db = hn::Set(d, c.db);
  for (std::size_t r0 = 0; r0 < kEllSlice; r0 += lanes) {
    const std::size_t row = slice * kEllSlice + r0;
    V la, lb, a, b;
    hn::LoadInterleaved2(d, sums + 2 * r0, la, lb);
    hn::LoadInterleaved2(d, s.from + 2 * row, a, b);
    V f, g;
    if constexpr (M == ReactionModel::turk) {
      const V ab = hn::Mul(a, b);
      f = hn::Mul(rate, hn::Sub(hn::Set(d, 16.0), ab));
      g = hn::Mul(rate, hn::Sub(hn::Sub(ab, b), hn::LoadU(d, s.beta + row)));
    } else if constexpr (M == ReactionModel::gray_scott) {
      const V ab2 = hn::Mul(hn::Mul(a, b), b);
      f = hn::Add(hn::Neg(ab2), hn::Mul(hn::Set(d, c.feed), hn::Sub(hn::Set(d, 1.0), a)));
      g = hn::Sub(ab2, hn::Mul(hn::Set(d, c.feed_kill), b));
    } else {
      const V a2 = hn::Mul(a, a);
      const V q =
          hn::Div(a2, hn::Mul(hn::Add(hn::Set(d, 1.0), hn::Mul(hn::Set(d, c.kappa), a2)), b));
      f = hn::Mul(rate, hn::Add(hn::Sub(q, a), hn::Set(d, c.sigma)));
      g = hn::Mul(hn::Set(d, c.rate_nu), hn::Sub(a2, b));
    }
    const V next_a =
        AtLeast(hn::Add(a, hn::Mul(dt, hn::Add(f, hn::Mul(da, la)))), hn::Set(d, c.floor_a));
    const V next_b =
        AtLeast(hn::Add(b, hn::Mul(dt, hn::Add(g, hn::Mul(db, lb)))), hn::Set(d, c.floor_b));
    hn::StoreInterleaved2(next_a, next_b, d, s.to + 2 * row);
  }
}

template <ReactionModel M>
void Slices(const EllMatrix& m, const EllStep& s, std::size_t first, std::size_t last) {
  // Software-pipelined: a slice is updated after the next one's sums, so the sums' 16-byte
  // stores have reached the cache before the wider loads read them back (a load spanning
  // several stores still in flight would wait for them).
  HWY_ALIGN double sums[2][2 * kEllSlice];
  for (std::size_t slice = first; slice <= last; ++slice) {
    if (slice < last) {
      double* out = sums[slice & 1];
      switch (m.width[slice]) {
        case 3:
          SliceSums<3>(m, s, slice, out);
          break;
        case 4:
          SliceSums<4>(m, s, slice, out);
          break;
        case 5:
          SliceSums<5>(m, s, slice, out);
          break;
        case 6:
          SliceSums<6>(m, s, slice, out);
          break;
        case 7:
          SliceSums<7>(m, s, slice, out);
          break;
        case 8:
          SliceSums<8>(m, s, slice, out);
          break;
        case 9:
          SliceSums<9>(m, s, slice, out);
          break;
        case 10:
          SliceSums<10>(m, s, slice, out);
          break;
        default:
          SliceSums<0>(m, s, slice, out);
          break;
      }
    }
    if (slice > first) SliceUpdate<M>(s, slice - 1, sums[(slice - 1) & 1]);
  }
}

void EllSlices(const EllMatrix& m, const EllStep& s, std::size_t first, std::size_t last) {
  switch (s.model) {
    case ReactionModel::turk:
      return Slices<ReactionModel::turk>(m, s, first, last);
    case ReactionModel::meinhardt:
      return Slices<ReactionModel::meinhardt>(m, s, first, last);
    case ReactionModel::gray_scott:
      return Slices<ReactionModel::gray_scott>(m, s, first, last);
  }
}

}  // namespace texgen::surfaces::rd::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace texgen::surfaces::rd::detail {

HWY_EXPORT(EllSlices);

void ell_slices(const EllMatrix& matrix, const EllStep& step, std::size_t first, std::size_t last) {
  HWY_DYNAMIC_DISPATCH(EllSlices)(matrix, step, first, last);
}

}  // namespace texgen::surfaces::rd::detail
#endif  // HWY_ONCE
