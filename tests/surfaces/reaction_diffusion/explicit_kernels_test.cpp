// The fast explicit kernels against the generic CSR one: the periodic grid stencil agrees to
// rounding (its arithmetic is rearranged: fused multiply-adds), whether it sweeps several
// steps per tile or not; the mesh's sliced ELL in reverse Cuthill-McKee order agrees to
// rounding too (the mass is folded into its weights); each gives the same bytes on 1 and 2
// threads, and simulate() picks them by itself.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include <tbb/task_arena.h>

#include "laplacian/laplacian_test_meshes.hpp"
#include "texgen/surfaces/laplacian/cotan_laplacian.hpp"
#include "texgen/surfaces/laplacian/max_eigenvalue.hpp"
#include "texgen/surfaces/reaction_diffusion/explicit_stepper.hpp"
#include "texgen/surfaces/reaction_diffusion/grid.hpp"

namespace texgen::surfaces::rd {
namespace {

Reaction reaction_of(ReactionModel model) {
  Reaction r;
  r.model = model;
  if (model == ReactionModel::turk) r.beta = 12.2;
  if (model == ReactionModel::meinhardt) {
    r.rate = 0.02, r.kappa = 0.25, r.diffusion_a = 0.01, r.diffusion_b = 0.4;
  }
  if (model == ReactionModel::gray_scott) r.diffusion_a = 0.2, r.diffusion_b = 0.1;
  return r;
}

/// A state far from uniform (so diffusion and reaction both matter) and its beta.
Concentrations varied_state(const Reaction& r, std::size_t n, std::vector<double>& beta) {
  Concentrations s;
  beta.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double u = unit_hash(11, 2 * i), v = unit_hash(11, 2 * i + 1);
    if (r.model == ReactionModel::gray_scott) {
      s.a.push_back(0.3 + 0.7 * u), s.b.push_back(0.4 * v);
    } else if (r.model == ReactionModel::meinhardt) {
      s.a.push_back(0.5 + u), s.b.push_back(0.5 + v);
    } else {
      s.a.push_back(3.0 + 2.0 * u), s.b.push_back(2.0 + 3.0 * v);
    }
    beta[i] = 12.2 + 0.1 * (2.0 * unit_hash(3, i) - 1.0);
  }
  return s;
}

Concentrations run(StepKernel kernel, const Reaction& r, const DiffusionOperator& op,
                   const std::vector<double>& beta, const std::vector<std::uint8_t>& frozen,
                   const Concentrations& start, double dt, long steps, int threads,
                   std::string* name = nullptr) {
  Concentrations out;
  tbb::task_arena arena(threads);
  arena.execute([&] {
    ExplicitStepper stepper(r, op, beta, frozen, kernel);
    stepper.load(start);
    stepper.advance(dt, steps);
    stepper.store(out);
    if (name != nullptr) *name = stepper.kernel();
  });
  return out;
}

/// Largest |x - y| / (1 + |y|) over both species.
double relative_difference(const Concentrations& x, const Concentrations& y) {
  double worst = 0.0;
  for (std::size_t i = 0; i < x.a.size(); ++i) {
    worst = std::max(worst, std::abs(x.a[i] - y.a[i]) / (1.0 + std::abs(y.a[i])));
    worst = std::max(worst, std::abs(x.b[i] - y.b[i]) / (1.0 + std::abs(y.b[i])));
  }
  return worst;
}

bool same_bytes(const Concentrations& x, const Concentrations& y) {
  return x.a.size() == y.a.size() && x.b.size() == y.b.size() &&
         std::memcmp(x.a.data(), y.a.data(), x.a.size() * sizeof(double)) == 0 &&
         std::memcmp(x.b.data(), y.b.data(), x.b.size() * sizeof(double)) == 0;
}

/// The operator of an irregular mesh: a jittered icosphere (obtuse triangles, flips).
DiffusionOperator irregular_mesh_operator() {
  const CotanLaplacian lap = build_cotan_laplacian(testing::make_icosphere(3, 0.35));
  DiffusionOperator op;
  op.stiffness = lap.stiffness;
  op.mass = lap.mass * 400.0;  // a sphere of radius 20 pattern units
  op.max_eigenvalue = estimate_max_eigenvalue(lap) / 400.0;
  return op;
}

double stable_dt(const Reaction& r, const DiffusionOperator& op) {
  return 0.5 / (std::max(r.diffusion_a, r.diffusion_b) * op.max_eigenvalue + 1.0);
}

class RdExplicitKernels : public ::testing::TestWithParam<ReactionModel> {};

TEST_P(RdExplicitKernels, GridStencilAgreesWithCsrToRounding) {
  const Reaction r = reaction_of(GetParam());
  // 3 and 13: plain steps only (too small to sweep); 13, 40 and 200: a SIMD tail on every
  // target; 200: several tiles each way, the last ones partial.
  for (const int n : {3, 13, 40, 200}) {
    const DiffusionOperator op = periodic_grid_operator(n, 0.9);
    std::vector<double> beta;
    const Concentrations start = varied_state(r, op.mass.size(), beta);
    std::string name;
    const double dt = stable_dt(r, op);
    const Concentrations grid =
        run(StepKernel::grid_stencil, r, op, beta, {}, start, dt, 60, 1, &name);
    const Concentrations csr = run(StepKernel::csr, r, op, beta, {}, start, dt, 60, 1);
    EXPECT_EQ(name, "grid-stencil");
    EXPECT_LT(relative_difference(grid, csr), 1e-13) << "n = " << n;
    EXPECT_GT(relative_difference(grid, start), 1e-3);  // it did step
  }
}

TEST_P(RdExplicitKernels, GridSweepsGiveTheBitsOfSingleSteps) {
  const Reaction r = reaction_of(GetParam());
  const DiffusionOperator op = periodic_grid_operator(200, 0.9);
  std::vector<double> beta;
  const Concentrations start = varied_state(r, op.mass.size(), beta);
  const double dt = stable_dt(r, op);
  Concentrations swept, single;
  ExplicitStepper a(r, op, beta, {}, StepKernel::grid_stencil);
  a.load(start);
  a.advance(dt, 23);  // sweeps of 4 steps, one of 2, then a plain step
  a.store(swept);
  ExplicitStepper b(r, op, beta, {}, StepKernel::grid_stencil);
  b.load(start);
  for (int s = 0; s < 23; ++s) b.advance(dt, 1);
  b.store(single);
  EXPECT_TRUE(same_bytes(swept, single));
  EXPECT_EQ(a.last_change(), b.last_change());
}

TEST_P(RdExplicitKernels, MeshEllAgreesWithCsrToRounding) {
  const Reaction r = reaction_of(GetParam());
  const DiffusionOperator op = irregular_mesh_operator();
  std::vector<double> beta;
  const Concentrations start = varied_state(r, op.mass.size(), beta);
  std::string name;
  const double dt = stable_dt(r, op);
  const Concentrations ell = run(StepKernel::mesh_ell, r, op, beta, {}, start, dt, 60, 1, &name);
  const Concentrations csr = run(StepKernel::csr, r, op, beta, {}, start, dt, 60, 1);
  EXPECT_EQ(name, "mesh-ell");
  EXPECT_LT(relative_difference(ell, csr), 1e-13);
  EXPECT_GT(relative_difference(ell, start), 1e-3);
}

TEST_P(RdExplicitKernels, SameBytesOnOneAndTwoThreads) {
  const Reaction r = reaction_of(GetParam());
  const DiffusionOperator grid_op = periodic_grid_operator(96, 1.0);
  const DiffusionOperator mesh_op = irregular_mesh_operator();
  for (const DiffusionOperator* op : {&grid_op, &mesh_op}) {
    std::vector<double> beta;
    const Concentrations start = varied_state(r, op->mass.size(), beta);
    for (const StepKernel kernel : {StepKernel::automatic, StepKernel::mesh_ell, StepKernel::csr}) {
      const double dt = stable_dt(r, *op);
      const Concentrations one = run(kernel, r, *op, beta, {}, start, dt, 40, 1);
      const Concentrations two = run(kernel, r, *op, beta, {}, start, dt, 40, 2);
      EXPECT_TRUE(same_bytes(one, two)) << static_cast<int>(kernel);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(RdModels, RdExplicitKernels,
                         ::testing::Values(ReactionModel::turk, ReactionModel::meinhardt,
                                           ReactionModel::gray_scott),
                         [](const auto& model_info) {
                           switch (model_info.param) {
                             case ReactionModel::turk:
                               return std::string("Turk");
                             case ReactionModel::meinhardt:
                               return std::string("Meinhardt");
                             default:
                               return std::string("GrayScott");
                           }
                         });

TEST(RdExplicitKernelsFrozen, FrozenCellsKeepTheirValuesInEveryKernel) {
  const Reaction r = reaction_of(ReactionModel::turk);
  const DiffusionOperator grid_op = periodic_grid_operator(20, 1.0);
  const DiffusionOperator mesh_op = irregular_mesh_operator();
  for (const DiffusionOperator* op : {&grid_op, &mesh_op}) {
    std::vector<double> beta;
    const std::size_t n = static_cast<std::size_t>(op->mass.size());
    const Concentrations start = varied_state(r, n, beta);
    std::vector<std::uint8_t> frozen(n, 0);
    for (std::size_t i = 0; i < n; i += 7) frozen[i] = 1;
    frozen[0] = frozen[n - 1] = 1;  // the grid's corners: ghosts of frozen cells
    const double dt = stable_dt(r, *op);
    const Concentrations fast = run(StepKernel::automatic, r, *op, beta, frozen, start, dt, 30, 2);
    const Concentrations csr = run(StepKernel::csr, r, *op, beta, frozen, start, dt, 30, 2);
    EXPECT_LT(relative_difference(fast, csr), 1e-13);
    for (std::size_t i = 0; i < n; ++i) {
      if (frozen[i] == 0) continue;
      ASSERT_EQ(fast.a[i], start.a[i]);
      ASSERT_EQ(fast.b[i], start.b[i]);
    }
  }
}

TEST(RdExplicitKernelsChoice, SimulatePicksTheStencilOnAGridAndEllOnAMesh) {
  const Reaction r = reaction_of(ReactionModel::turk);
  StepControls c;
  c.scheme = "explicit";
  c.max_time = 20.0;
  const DiffusionOperator grid_op = periodic_grid_operator(16, 1.0);
  const DiffusionOperator mesh_op = irregular_mesh_operator();
  for (const DiffusionOperator* op : {&grid_op, &mesh_op}) {
    std::vector<double> beta;
    Concentrations s = varied_state(r, op->mass.size(), beta);
    const StepReport report = simulate(r, *op, beta, {}, c, s, core::Progress::silent());
    EXPECT_EQ(report.kernel, op == &grid_op ? "grid-stencil" : "mesh-ell");
    EXPECT_GT(report.steps, 0);
  }
}

TEST(RdExplicitKernelsChoice, LastChangeIsTheLastStepsLargestChange) {
  const Reaction r = reaction_of(ReactionModel::gray_scott);
  const DiffusionOperator op = irregular_mesh_operator();
  std::vector<double> beta;
  const Concentrations start = varied_state(r, op.mass.size(), beta);
  const double dt = stable_dt(r, op);
  for (const StepKernel kernel : {StepKernel::mesh_ell, StepKernel::csr}) {
    const Concentrations before = run(kernel, r, op, beta, {}, start, dt, 9, 1);
    const Concentrations after = run(kernel, r, op, beta, {}, start, dt, 10, 1);
    double expected = 0.0;
    for (std::size_t i = 0; i < start.a.size(); ++i) {
      expected = std::max(
          {expected, std::abs(after.a[i] - before.a[i]), std::abs(after.b[i] - before.b[i])});
    }
    ExplicitStepper stepper(r, op, beta, {}, kernel);
    stepper.load(start);
    EXPECT_EQ(stepper.last_change(), 0.0);
    stepper.advance(dt, 4);
    stepper.advance(dt, 6);
    EXPECT_EQ(stepper.last_change(), expected);
    EXPECT_TRUE(stepper.healthy(1e6));
    EXPECT_FALSE(stepper.healthy(1e-3));
  }
}

}  // namespace
}  // namespace texgen::surfaces::rd
