#pragma once
// Internal: the sliced-ELL explicit step (mesh_ell_kernel.cpp, one copy per Highway target,
// chosen at run time): each row's sum Σ w·(u_j - u_i) as a pair (a, b) at once, then the
// reaction and update of a whole slice in SIMD.

#include <cstddef>

#include "reaction_diffusion/cell_update.hpp"

namespace texgen::surfaces::rd::detail {

/// Rows per ELL slice (the widest vector of doubles, AVX-512; narrower targets update a
/// slice in several vectors).
constexpr std::size_t kEllSlice = 8;

/// M⁻¹L without its diagonal in sliced ELL form: as the stiffness' rows sum to 0,
/// (M⁻¹L u)_i = Σ_j w_ij (u_j - u_i) over the off-diagonal entries, w_ij = L_ij / M_i.
/// Slice s holds rows [s·kEllSlice, (s+1)·kEllSlice), each with width[s] entries, row r's
/// at slice_start[s] + r·width[s] (row-major within the slice); an entry's column is the
/// offset of its cell's a in the interleaved state (2 × the cell's index). The weights are
/// stored in single precision (relative error ≤ 6e-8; the sums and the state are double):
/// 8 bytes an entry instead of 12 (the kernel is bound by memory traffic). Padding: weight
/// 0, column = the row's own cell.
struct EllMatrix {
  const std::size_t* slice_start = nullptr;
  const int* width = nullptr;
  const int* column = nullptr;
  const float* weight = nullptr;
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

/// Slices [first, last): per row, Σ w·(u_j - u_i) over its entries in order, then
/// update_cell()'s arithmetic (with the mass already in w) lane by lane, no fused
/// multiply-add: the same bits on every target, the CSR kernel's numbers to within the
/// weights' rounding.
void ell_slices(const EllMatrix& matrix, const EllStep& step, std::size_t first, std::size_t last);

}  // namespace texgen::surfaces::rd::detail
