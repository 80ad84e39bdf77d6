#pragma once
// Internal: the interface each explicit kernel implements (explicit_stepper.hpp), and the
// factories of the three kernels.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "texgen/surfaces/reaction_diffusion/explicit_stepper.hpp"

namespace texgen::surfaces::rd {

struct ExplicitStepper::Impl {
  virtual ~Impl() = default;
  virtual void load(const Concentrations& state) = 0;
  virtual void store(Concentrations& state) const = 0;
  virtual void advance(double dt, long steps) = 0;
  virtual double last_change() const = 0;
  virtual bool healthy(double bound) const = 0;
  std::string kernel;
};

namespace detail {

using StepperImpl = ExplicitStepper::Impl;

/// The sparse product of op.stiffness (csr_stepper.cpp); `cells`: empty, or each cell's
/// reaction (same model as `reaction`).
std::unique_ptr<StepperImpl> make_csr_stepper(const Reaction& reaction, const DiffusionOperator& op,
                                              const std::vector<double>& beta,
                                              const std::vector<std::uint8_t>& frozen,
                                              const std::vector<Reaction>& cells = {});

/// The periodic 5-point stencil (grid_stepper.cpp); op.periodic_grid.cells >= 3.
std::unique_ptr<StepperImpl> make_grid_stepper(const Reaction& reaction,
                                               const DiffusionOperator& op,
                                               const std::vector<double>& beta,
                                               const std::vector<std::uint8_t>& frozen);

/// Sliced ELL in reverse Cuthill-McKee order (mesh_stepper.cpp).
std::unique_ptr<StepperImpl> make_mesh_stepper(const Reaction& reaction,
                                               const DiffusionOperator& op,
                                               const std::vector<double>& beta,
                                               const std::vector<std::uint8_t>& frozen);

/// Throws core::Error unless both species of `state` have n cells.
void check_state_size(const Concentrations& state, std::size_t n);

/// Largest |x[i] - y[i]| (NaN counts as +inf), in parallel; x and y of length n.
double max_difference(const double* x, const double* y, std::size_t n);

/// True when every |x[i]| < bound (NaN fails), in parallel.
bool all_below(const double* x, std::size_t n, double bound);

}  // namespace detail
}  // namespace texgen::surfaces::rd
