#pragma once
// Internal: the SIMD row kernel of the periodic 5-point stencil, fused with the reaction
// (grid_stencil.cpp, one copy per Highway target, chosen at run time).

#include <cstddef>

#include "reaction_diffusion/cell_update.hpp"

namespace texgen::surfaces::rd::detail {

/// One output row of the grid from three input rows.
struct StencilRow {
  /// Input rows j-1, j, j+1 (wrapped) of a and b. Each must have readable ghosts at [-1]
  /// (a copy of cell count-1) and [count] (a copy of cell 0).
  const double* a[3] = {};
  const double* b[3] = {};
  const double* beta = nullptr;  ///< per cell of the row (read by Turk's model only)
  double* out_a = nullptr;       ///< cells [0, count) are written (not the ghosts)
  double* out_b = nullptr;
  std::size_t count = 0;
};

/// Everything a row needs besides its cells.
struct StencilConstants {
  ReactionModel model = ReactionModel::turk;
  CellConstants cell;
  double inverse_mass = 0.0;  ///< 1 / h²
  double dt = 0.0;
};

/// Steps the cells of `rows[0..count)`: per cell, L u = (((S + W) + (-4)·C) + E) + N (the
/// CSR order of an interior cell), then update_cell()'s arithmetic, lane by lane.
void stencil_rows(const StencilConstants& constants, const StencilRow* rows, std::size_t count);

}  // namespace texgen::surfaces::rd::detail
