#pragma once
/// \file
/// The plain kernels `texgen bench rd` measures the library's against: what one would write
/// first, scalar, with the model's formula inline.

#include <vector>

#include "texgen/surfaces/reaction_diffusion/simulate.hpp"

namespace texgen::bench {

/// One forward Euler step of Gray-Scott on an n × n periodic grid (cell (i, j) at j·n + i,
/// spacing h): a scalar 5-point stencil over separate a and b arrays, neighbours wrapped by
/// index, b and a floored at 0. `out` must have n² cells per species.
void reference_grid_step(const surfaces::rd::Reaction& gray_scott, int n, double h, double dt,
                         const surfaces::rd::Concentrations& in, surfaces::rd::Concentrations& out);

/// One forward Euler step of Turk's spots with a plain CSR sparse product of `op`'s stiffness
/// (two accumulators per row), floored at 0. `out` must have the operator's size.
void reference_csr_step(const surfaces::rd::Reaction& turk,
                        const surfaces::rd::DiffusionOperator& op, const std::vector<double>& beta,
                        double dt, const surfaces::rd::Concentrations& in,
                        surfaces::rd::Concentrations& out);

}  // namespace texgen::bench
