#pragma once
// Internal: the sliced-ELL explicit step (mesh_ell_kernel.cpp, one copy per Highway target,
// chosen at run time): each row's sum Σ w·u_j + d·u_i as a pair (a, b) at once, then the
// reaction and update of a whole slice in SIMD.

#include <cstddef>

#include "reaction_diffusion/cell_update.hpp"

namespace texgen::surfaces::rd::detail {

/// Rows per ELL slice (the widest vector of doubles, AVX-512; narrower targets update a
/// slice in several vectors).
constexpr std::size_t kEllSlice = 8;

/// M⁻¹L in sliced ELL form: its off-diagonal entries w_ij = L_ij / M_i, and per row its
/// diagonal d_i = L_ii / M_i apart, so (M⁻¹L u)_i = Σ_j w_ij u_j + d_i u_i with the row's own
/// (a, b) already at hand. Slice s holds rows [s·kEllSlice, (s+1)·kEllSlice), each with
/// width[s] entries, row r's at slice_start[s] + r·width[s] (row-major within the slice); an
/// entry's column is the offset of its cell's a in the interleaved state (2 × the cell's
/// index). Padding: weight 0, column = the row's own cell; padding rows: diagonal 0.
struct EllMatrix {
  const std::size_t* slice_start = nullptr;
  const int* width = nullptr;
  const int* column = nullptr;
  const double* weight = nullptr;
  const double* diagonal = nullptr;  ///< per row (padded to whole slices)
};

/// One step of the state: (a, b) interleaved per cell, in the ELL's cell order, padded to
/// whole slices (padding rows are computed too, from their own values).
struct EllStep {
  const double* from = nullptr;  ///< a₀, b₀, a₁, b₁, ...
  double* to = nullptr;
  const double* beta = nullptr;
  ReactionModel model = ReactionModel::turk;
  CellConstants cell;
  double dt = 0.0;
};

/// Slices [first, last): per row, Σ w·u_j over its entries in order plus d·u_i, then
/// update_cell()'s arithmetic (the mass already in w and d) lane by lane, no fused
/// multiply-add: the same bits on every target, the CSR kernel's numbers to rounding.
void ell_slices(const EllMatrix& matrix, const EllStep& step, std::size_t first, std::size_t last);

}  // namespace texgen::surfaces::rd::detail
