// Time stepping where it fails: a step above the explicit limit, a blow-up to recover from, a
// reaction that runs away whatever the step, and explicit against IMEX where both are stable.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "texgen/core/error.hpp"
#include "texgen/surfaces/reaction_diffusion/grid.hpp"
#include "texgen/surfaces/reaction_diffusion/simulate.hpp"

namespace texgen::surfaces::rd {
namespace {

struct SmallGrid {
  DiffusionOperator op = periodic_grid_operator(32, 1.0);
  std::vector<Eigen::Vector3d> positions;
  SmallGrid() {
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i) positions.emplace_back(i + 0.5, j + 0.5, 0.0);
  }
};

Reaction turk() {
  Reaction r;
  r.beta = 12.2;
  return r;
}

bool all_finite(const Concentrations& s) {
  for (std::size_t i = 0; i < s.a.size(); ++i) {
    if (!std::isfinite(s.a[i]) || !std::isfinite(s.b[i])) return false;
  }
  return true;
}

TEST(RdStepping, AStepAboveTheExplicitLimitIsHandled) {
  SmallGrid grid;
  std::vector<double> beta;
  Concentrations s = initial_state(turk(), 5, grid.positions, 1024.0, beta);
  StepControls c;
  c.scheme = "explicit";
  c.max_time = 500.0;
  c.dt = 8.0;  // the limit is 2 / (0.125 · 8 + |J|) ≈ 1.8
  const StepReport report = simulate(turk(), grid.op, beta, {}, c, s, core::Progress::silent());
  EXPECT_LT(report.explicit_limit, 2.0);
  EXPECT_EQ(report.scheme, "imex") << report.why;  // the implicit path takes the step
  EXPECT_NE(report.why.find("exceeds the explicit limit"), std::string::npos) << report.why;
  EXPECT_TRUE(all_finite(s));
}

TEST(RdStepping, ABlowUpIsCaughtAndRecoveredFrom) {
  // An operator whose λmax bound is 25 times too low (as a wrong estimate would be): the
  // explicit step it allows is unstable, the state runs away within a few steps, and the
  // stepper must catch it, go back and finish with smaller or implicit steps.
  SmallGrid grid;
  DiffusionOperator understated = grid.op;
  understated.max_eigenvalue /= 25.0;
  std::vector<double> beta;
  Concentrations s = initial_state(turk(), 5, grid.positions, 1024.0, beta);
  StepControls c;
  c.max_time = 400.0;
  const StepReport report = simulate(turk(), understated, beta, {}, c, s, core::Progress::silent());
  EXPECT_GE(report.recoveries, 1) << report.why;
  EXPECT_NE(report.why.find("blow-up"), std::string::npos) << report.why;
  EXPECT_LT(report.dt, report.explicit_limit);
  EXPECT_TRUE(all_finite(s));
  EXPECT_GE(report.time, c.max_time);  // it finished the run
  // The recovered run is the pattern the honest operator grows (both implicit or explicit
  // below the true limit; first order in dt: close, not equal).
  Concentrations honest = initial_state(turk(), 5, grid.positions, 1024.0, beta);
  c.scheme = "imex";
  c.dt = report.dt;
  simulate(turk(), grid.op, beta, {}, c, honest, core::Progress::silent());
  double worst = 0.0;
  for (std::size_t i = 0; i < s.b.size(); ++i)
    worst = std::max(worst, std::abs(s.b[i] - honest.b[i]));
  EXPECT_LT(worst, 0.5) << worst;
}

TEST(RdStepping, ARunawayReactionIsRefusedAndTheStateStaysFinite) {
  // Gierer-Meinhardt without saturation, a slow inhibitor and b starting at its floor:
  // a' ≈ s·a²/b blows up within ~b/(s·a) = 5e-5 time units, far below any step the
  // recovery tries (it halves dt 8 times), so none can succeed.
  Reaction r;
  r.model = ReactionModel::meinhardt;
  r.rate = 0.02;
  r.kappa = 0.0;
  r.nu = 0.01;
  r.diffusion_a = 0.01;
  r.diffusion_b = 0.4;
  SmallGrid grid;
  std::vector<double> beta(grid.positions.size(), 0.0);
  Concentrations s{std::vector<double>(beta.size(), 1.0), std::vector<double>(beta.size(), 1e-6)};
  for (std::size_t i = 0; i < s.a.size(); ++i) s.a[i] = 1.0 + 0.5 * unit_hash(3, i);
  StepControls c;
  c.max_time = 20000.0;
  EXPECT_THROW(simulate(r, grid.op, beta, {}, c, s, core::Progress::silent()), core::Error);
  EXPECT_TRUE(all_finite(s));  // the last good state, not the runaway one
}

TEST(RdStepping, ExplicitAndImexAgreeWhereBothAreStable) {
  SmallGrid grid;
  std::vector<double> beta;
  const Concentrations start = initial_state(turk(), 7, grid.positions, 1024.0, beta);
  StepControls c;
  c.max_time = 300.0;
  c.dt = 0.05;
  c.tolerance = 0.0;
  Concentrations explicit_state = start, imex_state = start;
  c.scheme = "explicit";
  simulate(turk(), grid.op, beta, {}, c, explicit_state, core::Progress::silent());
  c.scheme = "imex";
  simulate(turk(), grid.op, beta, {}, c, imex_state, core::Progress::silent());
  double worst = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < start.a.size(); ++i) {
    worst = std::max(worst, std::abs(explicit_state.b[i] - imex_state.b[i]));
    scale = std::max(scale, std::abs(explicit_state.b[i] - start.b[i]));
  }
  ASSERT_GT(scale, 0.0);
  // Both are first order in dt: they differ by O(dt), far below the change itself.
  EXPECT_LT(worst, 0.02 * scale + 1e-3) << worst << " vs change " << scale;
}

TEST(RdStepping, ImexReachesSteadyState) {
  // A cell held at its floor keeps its reaction rate in the IMEX step: zeroing it (as the
  // explicit residual does) let implicit diffusion fill the cell step after step, and IMEX
  // never settled (residual 0.12 at any dt).
  const System system =
      make_system("spots", {{"domain", 30.0}, {"scheme", "imex"}, {"dt", 2.0}}, 4);
  const GridPattern grid = grow_on_grid(system, 0, core::Progress::silent());
  const StepReport& report = grid.pattern.stages.at(0);
  EXPECT_EQ(report.scheme, "imex");
  EXPECT_TRUE(report.steady) << report.residual << " at t = " << report.time;
}

}  // namespace
}  // namespace texgen::surfaces::rd
