#include "texgen/surfaces/laplacian/anisotropic_laplacian.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "laplacian/laplacian_test_meshes.hpp"
#include "texgen/core/error.hpp"
#include "texgen/surfaces/laplacian/cotan_laplacian.hpp"

namespace texgen::surfaces {
namespace {

using testing::make_grid;
using testing::make_icosphere;
using testing::vertex_function;

std::vector<glm::dvec3> random_directions(std::size_t count) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<glm::dvec3> d(count);
  for (auto& v : d) v = {u(rng), u(rng), u(rng)};
  return d;
}

double relative_difference(const Eigen::SparseMatrix<double>& a,
                           const Eigen::SparseMatrix<double>& b) {
  return (a - b).norm() / b.norm();
}

TEST(AnisotropicLaplacianTest, IsotropicTensorEqualsCotanWithoutFlips) {
  const TriMesh mesh = make_icosphere(3, 0.4);  // with negative cotan weights
  const CotanLaplacian cotan = build_cotan_laplacian(mesh, {.intrinsic_delaunay = false});
  const CotanLaplacian aniso =
      build_anisotropic_laplacian(mesh, random_directions(mesh.n_faces()), 1.0, 1.0);
  const double diff = relative_difference(aniso.stiffness, cotan.stiffness);
  std::printf("[ isotropic ] relative difference to cotan %.3g; negative weights %zu / %zu\n", diff,
              aniso.report.negative_weights_before, cotan.report.negative_weights_before);
  EXPECT_LT(diff, 1e-12);
  EXPECT_EQ((aniso.mass - cotan.mass).norm(), 0.0);
  EXPECT_GT(cotan.report.negative_weights_before, 0u);
  EXPECT_EQ(aniso.report.negative_weights_before, cotan.report.negative_weights_before);
  EXPECT_EQ(aniso.report.negative_weights_after, aniso.report.negative_weights_before);
  EXPECT_EQ(aniso.report.flips, 0u);
  EXPECT_EQ(aniso.report.method, "anisotropic");
  const Eigen::SparseMatrix<double> transposed = aniso.stiffness.transpose();
  EXPECT_EQ((aniso.stiffness - transposed).norm(), 0.0);
}

TEST(AnisotropicLaplacianTest, InvalidDirectionsFallBackToTheMeanDiffusivity) {
  const TriMesh mesh = make_grid(6, 0.2);
  const CotanLaplacian cotan = build_cotan_laplacian(mesh, {.intrinsic_delaunay = false});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<glm::dvec3> d(mesh.n_faces(), glm::dvec3(0.0));
  for (std::size_t f = 0; f < d.size(); f += 3) d[f] = {0.0, 0.0, 2.0};  // along the normal
  for (std::size_t f = 1; f < d.size(); f += 3) d[f] = {nan, 1.0, 0.0};
  const CotanLaplacian aniso = build_anisotropic_laplacian(mesh, d, 3.0, 1.0);
  const Eigen::SparseMatrix<double> expected = 2.0 * cotan.stiffness;
  EXPECT_LT(relative_difference(aniso.stiffness, expected), 1e-12);
}

TEST(AnisotropicLaplacianTest, QuadraticFormsScaleWithAlongAndAcross) {
  const TriMesh mesh = make_grid(16, 0.3);
  const std::vector<glm::dvec3> along_x(mesh.n_faces(), glm::dvec3(1.0, 0.0, 0.0));
  const double along = 25.0, across = 0.5;
  const CotanLaplacian aniso = build_anisotropic_laplacian(mesh, along_x, along, across);
  const Eigen::VectorXd fx = vertex_function(mesh, [](double x, double, double) { return x; });
  const Eigen::VectorXd fy = vertex_function(mesh, [](double, double y, double) { return y; });
  // -uᵀKu = ∫ ∇uᵀ D ∇u: along · area for u = x, across · area for u = y (exact for linear u).
  const double qx = -fx.dot(aniso.stiffness * fx), qy = -fy.dot(aniso.stiffness * fy);
  std::printf(
      "[ anisotropic grid ] Q(x) = %.12f, Q(y) = %.12f, ratio %.9f (along/across %g); "
      "negative weights %zu interior, %zu boundary\n",
      qx, qy, qx / qy, along / across, aniso.report.negative_weights_after,
      aniso.report.negative_boundary_weights);
  EXPECT_NEAR(qx, along, 1e-9 * along);
  EXPECT_NEAR(qy, across, 1e-9 * along);
  EXPECT_NEAR(qx / qy, along / across, 1e-7 * along / across);
  // Strong anisotropy on a jittered grid gives negative weights; they are only reported.
  EXPECT_GT(aniso.report.negative_weights_after, 0u);
  const Eigen::VectorXd rows = aniso.stiffness * Eigen::VectorXd::Ones(fx.size());
  EXPECT_LT(rows.cwiseAbs().maxCoeff(), 1e-12 * aniso.stiffness.coeffs().cwiseAbs().maxCoeff());
}

TEST(AnisotropicLaplacianTest, RefusesBadArguments) {
  const TriMesh mesh = make_grid(3);
  const std::vector<glm::dvec3> d(mesh.n_faces(), glm::dvec3(1.0, 0.0, 0.0));
  const std::vector<glm::dvec3> short_d(mesh.n_faces() - 1, glm::dvec3(1.0, 0.0, 0.0));
  EXPECT_THROW(build_anisotropic_laplacian(mesh, short_d, 1.0, 1.0), core::Error);
  EXPECT_THROW(build_anisotropic_laplacian(mesh, d, -1.0, 1.0), core::Error);
  EXPECT_THROW(build_anisotropic_laplacian(mesh, d, 1.0, std::nan("")), core::Error);
  EXPECT_NO_THROW(build_anisotropic_laplacian(mesh, d, 1.0, 0.0));
}

}  // namespace
}  // namespace texgen::surfaces
