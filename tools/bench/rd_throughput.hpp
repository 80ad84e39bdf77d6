#pragma once
/// \file
/// `texgen bench rd` throughput: one explicit reaction-diffusion step per cell per step, on
/// one thread, by the library's kernel (ExplicitStepper, as simulate() uses it) against a
/// plain reference timed in the same run and the same rounds: a scalar periodic 5-point
/// stencil for the grid, a plain CSR sparse product for the mesh.

#include <cstddef>
#include <functional>
#include <string>

#include "texgen/surfaces/reaction_diffusion/simulate.hpp"

namespace texgen::bench {

/// Updates per second of the library kernel and of the reference on the same domain.
struct RdThroughput {
  std::string kernel;               ///< the library kernel's name ("grid-stencil", "mesh-ell")
  std::size_t cells = 0;            ///< cells (grid) or vertices (mesh)
  long steps = 0;                   ///< steps per timed run
  double updates_per_second = 0.0;  ///< library kernel, 1 thread, median
  double reference_updates_per_second = 0.0;  ///< reference, 1 thread, median
  double csr_updates_per_second = 0.0;        ///< the library's generic CSR kernel, 1 thread
  /// The same two from the thread's CPU time instead of wall time (medians): on a shared,
  /// loaded machine these leave out the time the thread waited for a core.
  double cpu_updates_per_second = 0.0;
  double cpu_reference_updates_per_second = 0.0;
  /// Largest |library - reference| / (1 + |reference|) after one timed run (same inputs).
  double max_relative_difference = 0.0;
};

/// Gray-Scott (the "gray-scott" system's defaults) on an n × n periodic grid of spacing 1,
/// from its initial state (seed 1), `steps` steps of 0.9 × the explicit limit per run;
/// `repeats` interleaved rounds, medians. `after_round` runs after each round (may be empty).
RdThroughput measure_grid_throughput(int n, long steps, int repeats,
                                     const std::function<void()>& after_round);

/// Turk's spots (the "spots" system's defaults) on `op` from its initial state (seed 1) at
/// cells `positions`, as measure_grid_throughput() does for the grid.
RdThroughput measure_mesh_throughput(const surfaces::rd::DiffusionOperator& op,
                                     const std::vector<Eigen::Vector3d>& positions, long steps,
                                     int repeats, const std::function<void()>& after_round);

}  // namespace texgen::bench
