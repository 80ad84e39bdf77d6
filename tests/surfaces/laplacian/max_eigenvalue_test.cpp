#include "texgen/surfaces/laplacian/max_eigenvalue.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include <Eigen/Dense>

#include "laplacian/laplacian_test_meshes.hpp"
#include "texgen/core/error.hpp"
#include "texgen/surfaces/laplacian/cotan_laplacian.hpp"

namespace texgen::surfaces {
namespace {

/// λmax of -M⁻¹L from the dense symmetric form over the vertices with mass.
double dense_max_eigenvalue(const CotanLaplacian& lap) {
  const Eigen::MatrixXd l = Eigen::MatrixXd(lap.stiffness);
  const Eigen::VectorXd s = lap.mass.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd a = -(s.asDiagonal() * l * s.asDiagonal());
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a, Eigen::EigenvaluesOnly)
      .eigenvalues()
      .maxCoeff();
}

void expect_tight_upper_estimate(const char* name, const TriMesh& mesh) {
  const CotanLaplacian lap = build_cotan_laplacian(mesh);
  const double exact = dense_max_eigenvalue(lap);
  const double estimate = estimate_max_eigenvalue(lap);
  std::printf("[ %s V=%zu ] λmax %.4f, estimate %.4f (%+.2f%%)\n", name, mesh.n_vertices(), exact,
              estimate, 100.0 * (estimate / exact - 1.0));
  EXPECT_GE(estimate, exact);
  EXPECT_LE(estimate, 1.10 * exact);
  EXPECT_EQ(estimate, estimate_max_eigenvalue(lap));  // deterministic
}

TEST(MaxEigenvalueLaplacianTest, WithinTenPercentAboveTheDenseValue) {
  expect_tight_upper_estimate("icosphere", testing::make_icosphere(2));
  expect_tight_upper_estimate("jittered icosphere", testing::make_icosphere(3, 0.4));
  expect_tight_upper_estimate("jittered grid", testing::make_grid(20, 0.3));
  expect_tight_upper_estimate("sheared grid", testing::make_sheared_grid(16, true));
}

TEST(MaxEigenvalueLaplacianTest, MasslessVerticesAndBadArguments) {
  TriMesh mesh = testing::make_grid(8);
  mesh.add_vertex({5.0, 5.0, 5.0});  // isolated: mass 0, left out
  const CotanLaplacian lap = build_cotan_laplacian(mesh);
  EXPECT_GT(estimate_max_eigenvalue(lap), 0.0);
  EXPECT_THROW(estimate_max_eigenvalue(lap, 0), core::Error);
  EXPECT_EQ(estimate_max_eigenvalue(CotanLaplacian{}), 0.0);
}

}  // namespace
}  // namespace texgen::surfaces
