#pragma once
// Internal: the SIMD kernels of the periodic 5-point stencil fused with the reaction
// (grid_stencil.cpp, one copy per Highway target, chosen at run time): plain rows, and
// temporally blocked sweeps of a tile.

#include <cstddef>

#include "reaction_diffusion/cell_update.hpp"

namespace texgen::surfaces::rd::detail {

/// Ghost columns on each side of a grid row (copies of the opposite edge), and the offset of
/// cell 0 in its row (rows start 64-byte aligned). A sweep of T ≤ kGhosts steps reads up to
/// T columns beyond its tile.
constexpr std::size_t kGhosts = 8;
constexpr std::size_t kLead = 8;
/// Rows a sweep keeps per intermediate step and species.
constexpr std::size_t kSlots = 3;

/// One species (or β) on an n × n grid: n rows of `stride` doubles, cell (i, j) at
/// data + j·stride + kLead + i for i in [-kGhosts, n + kGhosts).
struct PlaneView {
  double* data = nullptr;
  std::size_t stride = 0;
  double* row(std::size_t j) const { return data + j * stride + kLead; }
};

/// One output row of the grid from three input rows.
struct StencilRow {
  /// Input rows j-1, j, j+1 (wrapped) of a and b; cells -1 and count must be readable.
  const double* a[3] = {};
  const double* b[3] = {};
  const double* beta = nullptr;  ///< per cell of the row (read by Turk's model only)
  double* out_a = nullptr;       ///< cells [0, count) are written
  double* out_b = nullptr;
  std::size_t count = 0;
};

/// Everything a step needs besides its cells.
struct StencilConstants {
  ReactionModel model = ReactionModel::turk;
  CellConstants cell;
  double inverse_mass = 0.0;  ///< 1 / h²
  double dt = 0.0;
};

/// Steps the cells of `rows[0..count)`: per cell, with κ = dt·D/h², u·(1 - 4κ) + κ·((S + W) +
/// (E + N)) + dt·f(u), the reaction's linear and constant terms folded into the first and
/// last (fused multiply-adds); floored as update_cell() floors. Equal to update_cell() up
/// to rounding.
void stencil_rows(const StencilConstants& constants, const StencilRow* rows, std::size_t count);

/// A temporally blocked sweep: `steps` (2..kGhosts) steps of the cells [r0, r1) × [c0, c1)
/// of `to` from `from` (whose ghost columns must be set; those of `to` are not written).
/// Step L computes rows [r0 - (steps - L), r1 + (steps - L)) and columns
/// [c0 - (steps - L), c1 + (steps - L)) (wrapped rows; ghost columns), each intermediate row
/// once, kept in `ring` (ring_doubles(c1 - c0, steps) doubles, 64-byte aligned) until the
/// next step has used it. Each cell of each step is computed exactly as stencil_rows()
/// computes it, so the result is the same bits.
struct SweepTile {
  PlaneView from_a, from_b, to_a, to_b, beta;
  std::size_t n = 0;
  long steps = 0;
  long r0 = 0, r1 = 0, c0 = 0, c1 = 0;
  double* ring = nullptr;
};
std::size_t ring_doubles(long width, long steps);
void stencil_sweep(const StencilConstants& constants, const SweepTile& tile);

}  // namespace texgen::surfaces::rd::detail
