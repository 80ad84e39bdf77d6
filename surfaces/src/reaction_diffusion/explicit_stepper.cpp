// ExplicitStepper: argument checks, the kernel choice, and the reductions every kernel shares.

#include "texgen/surfaces/reaction_diffusion/explicit_stepper.hpp"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include "reaction_diffusion/cell_update.hpp"
#include "reaction_diffusion/stepper_impl.hpp"
#include "texgen/core/error.hpp"

namespace texgen::surfaces::rd {

double concentration_floor(const Reaction& reaction, bool species_b) {
  return species_b && reaction.model == ReactionModel::meinhardt ? 1e-6 : 0.0;
}

namespace detail {

CellConstants CellConstants::of(const Reaction& r) {
  CellConstants k;
  k.rate = r.rate;
  k.feed = r.feed;
  k.feed_kill = r.feed + r.kill;
  k.kappa = r.kappa;
  k.sigma = r.sigma;
  k.rate_nu = r.rate * r.nu;
  k.da = r.diffusion_a;
  k.db = r.diffusion_b;
  k.floor_a = concentration_floor(r, false);
  k.floor_b = concentration_floor(r, true);
  return k;
}

void check_state_size(const Concentrations& state, std::size_t n) {
  if (state.a.size() != n || state.b.size() != n) {
    throw core::Error("reaction-diffusion explicit step",
                      "the state has " + std::to_string(state.a.size()) + " and " +
                          std::to_string(state.b.size()) + " cells, the operator " +
                          std::to_string(n));
  }
}

double max_difference(const double* x, const double* y, std::size_t n) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, n, 8192), 0.0,
      [&](const tbb::blocked_range<std::size_t>& range, double worst) {
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
          const double d = std::abs(x[i] - y[i]);
          worst = d > worst ? d : (std::isnan(d) ? HUGE_VAL : worst);
        }
        return worst;
      },
      [](double p, double q) { return std::max(p, q); });
}

bool all_below(const double* x, std::size_t n, double bound) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, n, 8192), true,
      [&](const tbb::blocked_range<std::size_t>& range, bool ok) {
        for (std::size_t i = range.begin(); i < range.end() && ok; ++i) {
          ok = std::abs(x[i]) < bound;
        }
        return ok;
      },
      [](bool p, bool q) { return p && q; });
}

}  // namespace detail

ExplicitStepper::ExplicitStepper(const Reaction& reaction, const DiffusionOperator& op,
                                 const std::vector<double>& beta,
                                 const std::vector<std::uint8_t>& frozen, StepKernel kernel,
                                 const std::vector<Reaction>& cells) {
  const auto n = static_cast<std::size_t>(op.mass.size());
  if (n == 0 || static_cast<std::size_t>(op.stiffness.rows()) != n ||
      static_cast<std::size_t>(op.stiffness.cols()) != n || beta.size() != n ||
      (!frozen.empty() && frozen.size() != n) || (!cells.empty() && cells.size() != n)) {
    throw core::Error("reaction-diffusion explicit step",
                      "operator, beta, frozen and cell sizes differ (or the domain is empty)");
  }
  if (!cells.empty()) {
    impl_ = detail::make_csr_stepper(reaction, op, beta, frozen, cells);
    return;
  }
  const PeriodicGridShape& grid = op.periodic_grid;
  const bool is_grid = grid.cells >= 3 && static_cast<std::size_t>(grid.cells) * grid.cells == n;
  if (kernel == StepKernel::automatic)
    kernel = is_grid ? StepKernel::grid_stencil : StepKernel::mesh_ell;
  if (kernel == StepKernel::grid_stencil && !is_grid) kernel = StepKernel::csr;
  switch (kernel) {
    case StepKernel::grid_stencil:
      impl_ = detail::make_grid_stepper(reaction, op, beta, frozen);
      break;
    case StepKernel::mesh_ell:
      impl_ = detail::make_mesh_stepper(reaction, op, beta, frozen);
      break;
    default:
      impl_ = detail::make_csr_stepper(reaction, op, beta, frozen);
      break;
  }
}

ExplicitStepper::~ExplicitStepper() = default;

void ExplicitStepper::load(const Concentrations& state) {
  impl_->load(state);
}

void ExplicitStepper::store(Concentrations& state) const {
  impl_->store(state);
}

void ExplicitStepper::advance(double dt, long steps) {
  if (steps > 0) impl_->advance(dt, steps);
}

double ExplicitStepper::last_change() const {
  return impl_->last_change();
}

bool ExplicitStepper::healthy(double bound) const {
  return impl_->healthy(bound);
}

const std::string& ExplicitStepper::kernel() const {
  return impl_->kernel;
}

}  // namespace texgen::surfaces::rd
