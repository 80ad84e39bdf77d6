#pragma once
// Internal: the sliced-ELL explicit step (mesh_ell_kernel.cpp, one copy per Highway target,
// chosen at run time): each row's sum as a pair (a, b) at once, then the reaction and update
// of a whole slice in SIMD.

#include <cstddef>

#include "reaction_diffusion/cell_update.hpp"

namespace texgen::surfaces::rd::detail {

/// Rows per ELL slice (the widest vector of doubles, AVX-512; narrower targets update a
/// slice in several vectors).
constexpr std::size_t kEllSlice = 8;

/// A stiffness in sliced ELL form: slice s holds rows [s·kEllSlice, (s+1)·kEllSlice), each
/// with width[s] entries, row r's at slice_start[s] + r·width[s] (row-major within the
/// slice); an entry's column is the offset of its cell's a in the interleaved state
/// (2 × the cell's index). Padding: value 0, column = a real cell's.
struct EllMatrix {
  const std::size_t* slice_start = nullptr;
  const int* width = nullptr;
  const int* column = nullptr;
  const double* value = nullptr;
};

/// One step of the state: (a, b) interleaved per cell, in the ELL's cell order, padded to
/// whole slices (padding rows are computed too, from their own values).
struct EllStep {
  const double* from = nullptr;  ///< a₀, b₀, a₁, b₁, ...
  double* to = nullptr;
  const double* inverse_mass = nullptr;
  const double* beta = nullptr;
  ReactionModel model = ReactionModel::turk;
  CellConstants cell;
  double dt = 0.0;
};

/// Slices [first, last): per row, the sum of value·u over its entries in order, then
/// update_cell()'s arithmetic lane by lane (no fused multiply-add): the CSR kernel's bits.
void ell_slices(const EllMatrix& matrix, const EllStep& step, std::size_t first, std::size_t last);

}  // namespace texgen::surfaces::rd::detail
