#pragma once
/// \file
/// Explicit (forward Euler) steps of a two-species reaction with diffusion, reaction and
/// diffusion fused in one pass per step, with the fastest kernel the operator allows:
/// - "grid-stencil": a periodic 5-point stencil in SIMD (Highway, dispatched at run time),
///   when the operator says it is a periodic grid (DiffusionOperator::periodic_grid), 4 steps
///   per sweep of each 64 × 128-cell tile (temporal blocking);
/// - "mesh-ell": a sliced fixed-width (ELL) copy of M⁻¹L (off-diagonal entries; the
///   diagonal per row apart) in a locality-preserving (reverse Cuthill-McKee) cell order, the
///   concentrations interleaved per cell, the reaction and update in SIMD;
/// - "csr": the sparse product of the stiffness as given (any operator);
/// - "csr-varying": "csr" with each cell's own reaction (parameters varying over the domain).
///
/// Every kernel computes each cell from the previous step alone, so results do not depend on
/// the thread count (the same bytes), nor on the SIMD target. "mesh-ell" applies M⁻¹ to each
/// entry instead of to the row's sum, and "grid-stencil" rearranges the arithmetic (fused
/// multiply-adds): both agree with "csr" to rounding. All in double. The step, per cell i,
/// with r = M⁻¹ L u and (f, g) the reaction:
///   a ← max(a + dt·(f + Da·r_a), floor_a),  b ← max(b + dt·(g + Db·r_b), floor_b),
/// floors 0 (Meinhardt's b: 1e-6); frozen cells keep their values. NaN stays NaN.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "texgen/surfaces/reaction_diffusion/simulate.hpp"
#include "texgen/surfaces/reaction_diffusion/system.hpp"

namespace texgen::surfaces::rd {

/// Which kernel an ExplicitStepper uses.
enum class StepKernel {
  automatic,     ///< grid_stencil for a periodic grid, else mesh_ell
  csr,           ///< the generic sparse product
  grid_stencil,  ///< needs op.periodic_grid (falls back to csr without it)
  mesh_ell,      ///< any operator
};

/// Lower bound of a concentrations: a ≥ 0; b ≥ 0 (Meinhardt divides by b: b ≥ 1e-6).
double concentration_floor(const Reaction& reaction, bool species_b);

/// Steps one domain explicitly. It keeps the state in its own layout (cell order, padding):
/// load() it, advance(), store() it back in the caller's cell order.
class ExplicitStepper {
 public:
  /// `beta`: per cell (Turk's β; ignored by other models); `frozen`: empty or per cell,
  /// non-zero = the cell keeps its values. Sizes must match op (throws core::Error).
  /// The operator, beta and frozen are copied: they need not outlive the stepper.
  /// `cells`: empty, or one reaction per cell (same model; then the "csr-varying" kernel).
  ExplicitStepper(const Reaction& reaction, const DiffusionOperator& op,
                  const std::vector<double>& beta, const std::vector<std::uint8_t>& frozen,
                  StepKernel kernel = StepKernel::automatic,
                  const std::vector<Reaction>& cells = {});
  ~ExplicitStepper();
  ExplicitStepper(const ExplicitStepper&) = delete;
  ExplicitStepper& operator=(const ExplicitStepper&) = delete;

  /// Sets the state (sizes must match the operator's; throws core::Error).
  void load(const Concentrations& state);
  /// The current state, in the caller's cell order.
  void store(Concentrations& state) const;
  /// `steps` ≥ 0 forward Euler steps of `dt` time units, in parallel in the calling TBB arena.
  void advance(double dt, long steps);
  /// Largest |u_now - u_before| over all cells and both species, for the last step advanced
  /// (0 before any step; NaN propagates as +inf).
  double last_change() const;
  /// True when every concentration is finite and of magnitude below `bound`.
  bool healthy(double bound) const;
  /// "grid-stencil", "mesh-ell", "csr" or "csr-varying".
  const std::string& kernel() const;

  struct Impl;  ///< one per kernel (internal)

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace texgen::surfaces::rd
