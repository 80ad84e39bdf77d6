#pragma once
/// \file
/// Time stepping of a two-species reaction on any discrete domain (a periodic grid, a mesh)
/// given its diffusion operator ∇²u ≈ M⁻¹ L u: explicit (forward Euler, by the fastest
/// kernel of ExplicitStepper: explicit_stepper.hpp) or IMEX (implicit diffusion by a cached
/// sparse Cholesky factorisation, explicit reaction), chosen from the stability limits;
/// stops at steady state; detects blow-up (NaN, Inf, runaway growth) and recovers with
/// smaller or implicit steps. Concentrations stay finite and ≥ 0.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/SparseCore>
#include <nlohmann/json.hpp>

#include "texgen/core/progress.hpp"
#include "texgen/surfaces/reaction_diffusion/system.hpp"

namespace texgen::surfaces::rd {

/// The structure of an operator that is the 5-point Laplacian of a periodic square grid, as
/// periodic_grid_operator() (grid.hpp) builds it: simulate() then steps it with a dedicated
/// stencil kernel instead of the sparse product. cells = 0: no such structure.
struct PeriodicGridShape {
  int cells = 0;         ///< n: cells per side (the operator has n² cells, index j·n + i)
  double spacing = 0.0;  ///< h: cell edge, pattern units
};

/// ∇²u ≈ M⁻¹ L u on a domain of n cells (grid cells or mesh vertices).
struct DiffusionOperator {
  /// L: symmetric, rows sum to 0, off-diagonals ≥ 0 where the discretisation allows.
  Eigen::SparseMatrix<double, Eigen::RowMajor> stiffness;
  /// M: lumped cell areas, pattern units², > 0 (cells of area 0 must not be passed).
  Eigen::VectorXd mass;
  /// An upper estimate of the largest eigenvalue of -M⁻¹L (1 / pattern units²).
  double max_eigenvalue = 0.0;
  /// Set only when stiffness and mass are exactly the periodic 5-point grid operator of this
  /// shape (the fast kernels trust it); default: none.
  PeriodicGridShape periodic_grid;
};

/// State of a simulation: one concentration pair per cell.
struct Concentrations {
  std::vector<double> a, b;
};

/// How one stage is stepped.
struct StepControls {
  std::string scheme = "auto";  ///< "auto", "explicit" or "imex"
  double dt = 0.0;              ///< 0 = the largest stable step of the scheme
  double tolerance = 1e-6;  ///< steady state when the last step changed every value by < this × dt
  double max_time = 1e5;    ///< time units at most
  int threads = 0;          ///< worker threads, 0 = all cores (results do not depend on it)
};

/// What stepping did, for the manifest.
struct StepReport {
  std::string scheme;  ///< "explicit" or "imex"
  std::string why;     ///< why that scheme (limits compared, or asked)
  /// How explicit steps were computed: "grid-stencil", "mesh-ell" or "csr" (see
  /// ExplicitStepper); empty for IMEX.
  std::string kernel;
  double dt = 0.0;              ///< final time step, time units
  double explicit_limit = 0.0;  ///< 2 / (max(Da, Db) · λmax), time units
  long steps = 0;
  double time = 0.0;      ///< simulated time units
  double residual = 0.0;  ///< max |du/dt| at the end
  bool steady = false;    ///< residual < tolerance
  int recoveries = 0;     ///< blow-ups caught and recovered from
  double seconds = 0.0;   ///< wall time
  nlohmann::json to_json() const;
};

/// The initial state of `reaction` on the cells at `positions` (pattern units; 2D domains
/// use z = 0) whose total area is `area` (pattern units²): Turk's a = b = 4 with β jittered
/// per cell; Meinhardt's steady state ± 1 %; Gray-Scott's (1, 0) with seeded squares of
/// (0.5, 0.25), edge 20 pattern units (Pearson's 20-cell seed at his Du = 2e-5, in our
/// Da = 0.2 units), covering about a tenth of the area. Deterministic in
/// `seed`. Fills per-cell β (Turk; the mean β elsewhere) into `beta`.
Concentrations initial_state(const Reaction& reaction, std::uint64_t seed,
                             const std::vector<Eigen::Vector3d>& positions, double area,
                             std::vector<double>& beta);

/// A uniform number in [0, 1) from (seed, index): splitmix64, the same on every platform.
double unit_hash(std::uint64_t seed, std::uint64_t index);

/// Steps `state` under `reaction` and `op` until steady state or `controls.max_time`.
/// Cells with `frozen[i]` != 0 keep their values (Turk's cascade hand-over; empty = none).
/// `progress` advances to 1000 over the time limit. Throws core::Error when blow-up cannot
/// be recovered from (`state` then holds the last good state, finite). `cells`: empty, or
/// each cell's own reaction (parameters varying over the domain, variation.hpp; same model
/// as `reaction`): steps then use the "csr-varying" kernel, limits the largest diffusivity.
StepReport simulate(const Reaction& reaction, const DiffusionOperator& op,
                    const std::vector<double>& beta, const std::vector<std::uint8_t>& frozen,
                    const StepControls& controls, Concentrations& state, core::Progress& progress,
                    const std::vector<Reaction>& cells = {});

}  // namespace texgen::surfaces::rd
