// Explicit and IMEX stepping with scheme choice, steady-state stop and blow-up recovery.

#include "texgen/surfaces/reaction_diffusion/simulate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/task_arena.h>
#include <Eigen/SparseCholesky>

#include "texgen/core/error.hpp"
#include "texgen/surfaces/reaction_diffusion/explicit_stepper.hpp"
#include "texgen/surfaces/reaction_diffusion/stability.hpp"

namespace texgen::surfaces::rd {
namespace {

constexpr double kRunaway = 1e6;  // a concentration beyond this is a blow-up
// Explicit steps per IMEX step of the same wall time: on the bunny's 48,570-vertex simulation
// mesh an IMEX step (two serial sparse Cholesky solves) took 13.4 ms, a mesh-ell explicit
// step 0.14 ms (2 threads; a grid-stencil step is cheaper still).
constexpr double kImplicitStepCost = 64.0;

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

/// Lower bounds keep the concentrations physical (Turk clamps b at 0; Meinhardt divides by b).
double floor_a(const Reaction& r) {
  return concentration_floor(r, false);
}
double floor_b(const Reaction& r) {
  return concentration_floor(r, true);
}

/// A bound on the reaction Jacobian's spectral radius where the pattern lives.
double reaction_stiffness(const Reaction& r) {
  const Stability s = analyse_stability(r);
  auto norm = [&](double a, double b) {
    const double h = 1e-6;
    double f1, g1, f2, g2;
    react(r, r.beta, a + h, b, f1, g1);
    react(r, r.beta, a - h, b, f2, g2);
    const double fa = (f1 - f2) / (2 * h), ga = (g1 - g2) / (2 * h);
    react(r, r.beta, a, b + h, f1, g1);
    react(r, r.beta, a, b - h, f2, g2);
    const double fb = (f1 - f2) / (2 * h), gb = (g1 - g2) / (2 * h);
    return std::max(std::abs(fa) + std::abs(fb), std::abs(ga) + std::abs(gb));
  };
  double bound = 0.0;
  if (s.has_steady_state) bound = norm(s.a, s.b);
  if (r.model == ReactionModel::gray_scott)
    bound = std::max({bound, norm(0.5, 0.25), norm(1.0, 0.0)});
  if (r.model == ReactionModel::turk) bound = std::max(bound, norm(r.initial_a, r.initial_b));
  return std::max(bound, 1e-12);
}

/// The reaction rates of every cell into (da, db) (IMEX: diffusion is implicit); returns
/// max |rate| over unfrozen cells, +inf when one is not finite.
double rates(const Reaction& r, const std::vector<Reaction>& cells, const std::vector<double>& beta,
             const std::vector<std::uint8_t>& frozen, const Concentrations& s,
             std::vector<double>& da, std::vector<double>& db) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, s.a.size(), 1024), 0.0,
      [&](const tbb::blocked_range<std::size_t>& range, double worst) {
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
          react(cells.empty() ? r : cells[i], beta[i], s.a[i], s.b[i], da[i], db[i]);
          // The rates stay as they are: a cell at its floor whose reaction pulls it down is
          // held there by the clamp after the implicit solve, against what diffusion brings
          // in (zeroing the rate instead would let diffusion fill it, step after step). For
          // `worst` such a rate is no change.
          if (frozen.empty() || frozen[i] == 0) {
            const bool held_a = s.a[i] <= floor_a(r) && da[i] < 0.0;
            const bool held_b = s.b[i] <= floor_b(r) && db[i] < 0.0;
            worst =
                std::max({worst, held_a ? 0.0 : std::abs(da[i]), held_b ? 0.0 : std::abs(db[i])});
          }
          if (!std::isfinite(da[i]) || !std::isfinite(db[i])) worst = HUGE_VAL;
        }
        return worst;
      },
      [](double x, double y) { return std::max(x, y); });
}

bool is_frozen(const std::vector<std::uint8_t>& frozen, std::size_t i) {
  return !frozen.empty() && frozen[i] != 0;
}

/// True when every concentration is finite and below the runaway bound.
bool healthy(const Concentrations& s) {
  for (std::size_t i = 0; i < s.a.size(); ++i) {
    if (!(std::abs(s.a[i]) < kRunaway) || !(std::abs(s.b[i]) < kRunaway)) return false;
  }
  return true;
}

/// (M - dt D L) factorised once per species; frozen cells pinned by a huge mass. With a
/// diffusivity per cell (`per_cell`, else `diffusion` everywhere) it is (M D⁻¹ - dt L), the
/// same step and still symmetric.
class ImplicitDiffusion {
 public:
  ImplicitDiffusion(const DiffusionOperator& op, const std::vector<std::uint8_t>& frozen,
                    double diffusion, const std::vector<double>& per_cell, double dt)
      : mass_(op.mass) {
    for (Eigen::Index i = 0; i < mass_.size(); ++i) {
      if (is_frozen(frozen, static_cast<std::size_t>(i))) mass_[i] *= 1e12;
      if (!per_cell.empty()) mass_[i] /= per_cell[static_cast<std::size_t>(i)];
    }
    const double scale = per_cell.empty() ? diffusion : 1.0;
    Eigen::SparseMatrix<double> system = -dt * scale * Eigen::SparseMatrix<double>(op.stiffness);
    for (Eigen::Index i = 0; i < mass_.size(); ++i) system.coeffRef(i, i) += mass_[i];
    solver_.compute(system);
    if (solver_.info() != Eigen::Success) {
      throw core::Error("reaction-diffusion implicit step",
                        "the sparse Cholesky factorisation failed (a cell of zero area?)");
    }
  }
  /// u ← (M - dt D L)⁻¹ M (u + dt r).
  void solve(std::vector<double>& u, const std::vector<double>& rate, double dt) const {
    Eigen::VectorXd rhs(mass_.size());
    for (Eigen::Index i = 0; i < rhs.size(); ++i) {
      rhs[i] = mass_[i] * (u[static_cast<std::size_t>(i)] + dt * rate[static_cast<std::size_t>(i)]);
    }
    const Eigen::VectorXd x = solver_.solve(rhs);
    for (Eigen::Index i = 0; i < x.size(); ++i) u[static_cast<std::size_t>(i)] = x[i];
  }

 private:
  Eigen::VectorXd mass_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
};

}  // namespace

double unit_hash(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + index + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

Concentrations initial_state(const Reaction& r, std::uint64_t seed,
                             const std::vector<Eigen::Vector3d>& positions, double area,
                             std::vector<double>& beta) {
  const std::size_t n = positions.size();
  Concentrations s{std::vector<double>(n, r.initial_a), std::vector<double>(n, r.initial_b)};
  beta.assign(n, r.beta);
  switch (r.model) {
    case ReactionModel::turk:
      for (std::size_t i = 0; i < n; ++i) {
        beta[i] = r.beta + r.beta_jitter * (2.0 * unit_hash(seed, i) - 1.0);
      }
      break;
    case ReactionModel::meinhardt: {
      const Stability st = analyse_stability(r);
      const double a0 = st.has_steady_state ? st.a : 1.0, b0 = st.has_steady_state ? st.b : 1.0;
      for (std::size_t i = 0; i < n; ++i) {
        s.a[i] = a0 * (1.0 + 0.01 * (2.0 * unit_hash(seed, 2 * i) - 1.0));
        s.b[i] = b0 * (1.0 + 0.01 * (2.0 * unit_hash(seed, 2 * i + 1) - 1.0));
      }
      break;
    }
    case ReactionModel::gray_scott: {
      constexpr double kSide = 20.0;  // smaller seeds die out before a pattern forms
      Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;
      for (const auto& p : positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
      const auto squares = static_cast<std::size_t>(std::max(1.0, 0.1 * area / (kSide * kSide)));
      std::vector<Eigen::Vector3d> centres(squares);
      for (std::size_t k = 0; k < squares; ++k) {
        for (int axis = 0; axis < 3; ++axis) {
          centres[k][axis] =
              lo[axis] + (hi[axis] - lo[axis]) * unit_hash(seed ^ 0xabcdefull, 3 * k + axis);
        }
      }
      for (std::size_t i = 0; i < n; ++i) {
        for (const auto& c : centres) {
          if ((positions[i] - c).cwiseAbs().maxCoeff() <= 0.5 * kSide) {
            s.a[i] = 0.5;
            s.b[i] = 0.25;
          }
        }
        s.b[i] += 0.01 * unit_hash(seed, i);
      }
      break;
    }
  }
  return s;
}

StepReport simulate(const Reaction& r, const DiffusionOperator& op, const std::vector<double>& beta,
                    const std::vector<std::uint8_t>& frozen, const StepControls& c,
                    Concentrations& s, core::Progress& progress,
                    const std::vector<Reaction>& cells) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t n = s.a.size();
  if (n == 0 || static_cast<std::size_t>(op.mass.size()) != n || beta.size() != n ||
      (!frozen.empty() && frozen.size() != n) || (!cells.empty() && cells.size() != n)) {
    throw core::Error("reaction-diffusion simulation",
                      "state, operator, beta and cell sizes differ");
  }
  StepReport report;
  double d_max = std::max(r.diffusion_a, r.diffusion_b);
  double stiffness = reaction_stiffness(r);
  // Varying parameters: the largest diffusivity, and the stiffest reaction over a sample of
  // the cells (the blow-up check catches a stiffer cell between them).
  for (std::size_t i = 0; i < cells.size(); ++i) {
    d_max = std::max({d_max, cells[i].diffusion_a, cells[i].diffusion_b});
  }
  for (std::size_t i = 0; i < cells.size(); i += std::max<std::size_t>(1, cells.size() / 255)) {
    stiffness = std::max(stiffness, reaction_stiffness(cells[i]));
  }
  std::vector<double> cell_da, cell_db;
  for (const Reaction& cell : cells) {
    cell_da.push_back(cell.diffusion_a);
    cell_db.push_back(cell.diffusion_b);
  }
  report.explicit_limit = 2.0 / (d_max * op.max_eigenvalue + stiffness);
  const double explicit_dt = 0.9 * report.explicit_limit;
  const double reaction_dt = 0.2 / stiffness;  // explicit reaction: accurate, well inside 2/|J|
  bool implicit = false;
  if (c.scheme == "imex") {
    implicit = true;
    report.why = "asked (--set scheme=imex)";
  } else if (c.scheme == "explicit") {
    report.why = "asked (--set scheme=explicit)";
  } else {
    // An implicit step (two sparse Cholesky solves) costs about as much as 64 explicit ones.
    implicit = reaction_dt > kImplicitStepCost * explicit_dt;
    report.why = std::string(implicit ? "imex" : "explicit") + ": the explicit limit " +
                 number(report.explicit_limit) + " (2 / (D·λmax), λmax " +
                 number(op.max_eigenvalue) + ") against the reaction's step " +
                 number(reaction_dt) + " (0.2 / |J|)";
  }
  double dt = c.dt > 0.0 ? c.dt : (implicit ? reaction_dt : explicit_dt);
  if (c.dt > 0.0 && !implicit && c.dt > report.explicit_limit) {
    report.why += "; the step asked, " + number(c.dt) + ", exceeds the explicit limit " +
                  number(report.explicit_limit) + ": the implicit path takes it";
    implicit = true;
  }

  tbb::task_arena arena(c.threads == 0 ? tbb::task_arena::automatic : c.threads);
  arena.execute([&] {
    std::vector<double> da(n), db(n);
    std::unique_ptr<ImplicitDiffusion> solve_a, solve_b;
    std::unique_ptr<ExplicitStepper> stepper;
    auto factorise = [&] {
      solve_a = std::make_unique<ImplicitDiffusion>(op, frozen, r.diffusion_a, cell_da, dt);
      solve_b = std::make_unique<ImplicitDiffusion>(op, frozen, r.diffusion_b, cell_db, dt);
    };
    if (implicit) {
      factorise();
    } else {
      stepper =
          std::make_unique<ExplicitStepper>(r, op, beta, frozen, StepKernel::automatic, cells);
      stepper->load(s);
      report.kernel = stepper->kernel();
    }
    Concentrations checkpoint = s;
    double checkpoint_time = 0.0;
    long checkpoint_steps = 0;
    const long check_every = implicit ? 10 : 50;
    std::size_t progress_done = 0;
    const double fa = floor_a(r), fb = floor_b(r);
    while (report.time < c.max_time) {
      double worst = 0.0;
      Concentrations before;
      if (stepper) {
        long count = 0;
        double time = report.time;
        for (; count < check_every && time < c.max_time; ++count) time += dt;
        stepper->advance(dt, count);
        report.time = time;
        report.steps += count;
      } else {
        for (long k = 0; k < check_every && report.time < c.max_time; ++k) {
          if (k == check_every - 1 || report.time + dt >= c.max_time) before = s;
          worst = rates(r, cells, beta, frozen, s, da, db);
          solve_a->solve(s.a, da, dt);
          solve_b->solve(s.b, db, dt);
          for (std::size_t i = 0; i < n; ++i) {
            s.a[i] = std::max(s.a[i], fa);
            s.b[i] = std::max(s.b[i], fb);
          }
          report.time += dt;
          ++report.steps;
        }
      }
      const bool ok = stepper ? stepper->healthy(kRunaway) : healthy(s) && std::isfinite(worst);
      if (!ok) {
        // Blow-up: back to the last good state with a smaller step, implicit after two.
        if (++report.recoveries > 8) {
          s = checkpoint;  // the caller keeps the last good state
          throw core::Error("reaction-diffusion simulation",
                            "the concentrations blow up even with steps of " + number(dt) +
                                " time units; the parameters make the system run away");
        }
        s = checkpoint;
        report.time = checkpoint_time;
        report.steps = checkpoint_steps;
        dt *= 0.5;
        if (!implicit && report.recoveries >= 2) implicit = true;
        report.why += "; blow-up at t = " + number(report.time) + " caught, dt halved to " +
                      number(dt) + (implicit ? " (imex)" : "");
        if (implicit) {
          stepper.reset();
          factorise();
        } else {
          stepper->load(s);
        }
        continue;
      }
      // The residual is the last step's change per time unit: a concentration held at its
      // floor (Turk's b at 0) does not count as changing, whatever its rate says.
      if (stepper) {
        report.residual = stepper->last_change() / dt;
        stepper->store(checkpoint);
      } else {
        report.residual = 0.0;
        for (std::size_t i = 0; i < n && !before.a.empty(); ++i) {
          report.residual = std::max({report.residual, std::abs(s.a[i] - before.a[i]) / dt,
                                      std::abs(s.b[i] - before.b[i]) / dt});
        }
        checkpoint = s;
      }
      checkpoint_time = report.time;
      checkpoint_steps = report.steps;
      const auto done = static_cast<std::size_t>(1000.0 * report.time / c.max_time);
      if (done > progress_done) progress.advance(done - progress_done), progress_done = done;
      if (report.residual < c.tolerance) {
        report.steady = true;
        break;
      }
    }
    if (stepper) s = checkpoint;
    if (progress_done < 1000) progress.advance(1000 - progress_done);
  });
  report.scheme = implicit ? "imex" : "explicit";
  report.dt = dt;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

nlohmann::json StepReport::to_json() const {
  return {{"scheme", scheme},
          {"why", why},
          {"kernel", kernel},
          {"dt", dt},
          {"explicit_limit", explicit_limit},
          {"steps", steps},
          {"time", time},
          {"residual", residual},
          {"steady", steady},
          {"recoveries", recoveries},
          {"seconds", seconds}};
}

}  // namespace texgen::surfaces::rd
