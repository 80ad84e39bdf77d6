// Anisotropic diffusion on a mesh and on the periodic grid: stripes follow the direction
// asked for (issue: within 10 degrees), measured by the pattern's structure tensor.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <glm/geometric.hpp>

#include "texgen/core/error.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/surfaces/mesh/generators.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"
#include "texgen/surfaces/reaction_diffusion/grid.hpp"
#include "texgen/surfaces/reaction_diffusion/mesh.hpp"
#include "texgen/surfaces/reaction_diffusion/system.hpp"

namespace texgen::surfaces::rd {
namespace {

/// Angle (degrees, 0..90) between the stripes' mean direction and the x axis: the stripes
/// run across the dominant gradient, the major eigenvector of the area-weighted structure
/// tensor Σ ∇t ∇tᵀ over the faces.
double stripe_angle_to_x(const MeshPattern& grown) {
  Eigen::Matrix2d tensor = Eigen::Matrix2d::Zero();
  const TriMesh& mesh = grown.simulation;
  for (const TriMesh::FaceHandle f : mesh.faces()) {
    glm::dvec2 p[3];
    double t[3];
    int k = 0;
    for (const TriMesh::VertexHandle v : mesh.fv_range(f)) {
      const TriMesh::Point& q = mesh.point(v);
      p[k] = {q[0], q[1]};
      t[k++] = grown.pattern.t[static_cast<std::size_t>(v.idx())];
    }
    const glm::dvec2 e1 = p[1] - p[0], e2 = p[2] - p[0];
    const double det = e1.x * e2.y - e1.y * e2.x;
    if (std::abs(det) < 1e-18) continue;
    const double d1 = t[1] - t[0], d2 = t[2] - t[0];
    const Eigen::Vector2d g((d1 * e2.y - d2 * e1.y) / det, (d2 * e1.x - d1 * e2.x) / det);
    tensor += 0.5 * std::abs(det) * g * g.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(tensor);
  const Eigen::Vector2d across = solver.eigenvectors().col(1);  // largest eigenvalue
  // Stripes run perpendicular to `across`.
  const double angle = std::atan2(std::abs(across.x()), std::abs(across.y()));
  return angle * 180.0 / std::numbers::pi;
}

MeshPattern grow_stripes(double anisotropy, const char* direction) {
  const System system = make_system("stripes",
                                    {{"domain", 45.0},
                                     {"max_time", 20000.0},
                                     {"anisotropy", anisotropy},
                                     {"direction", direction}},
                                    5);
  return grow_on_mesh(build_surface_mesh(make_unit_square(4)), system, 2, core::Progress::silent());
}

TEST(MeshAnisotropy, StripesFollowTheAskedDirectionWithinTenDegrees) {
  // The same seed and mesh for both: an isotropic pattern cannot pass both checks.
  const MeshPattern along_x = grow_stripes(8.0, "x");
  const double x_angle = stripe_angle_to_x(along_x);
  ::testing::Test::RecordProperty("angle_to_x_asked_x", std::to_string(x_angle));
  EXPECT_LT(x_angle, 10.0);
  EXPECT_TRUE(along_x.to_json().contains("direction_field"));
  const MeshPattern along_y = grow_stripes(8.0, "y");
  const double y_angle = stripe_angle_to_x(along_y);
  ::testing::Test::RecordProperty("angle_to_x_asked_y", std::to_string(y_angle));
  EXPECT_GT(y_angle, 80.0);
}

/// Angle (degrees, in [0, 180)) of a periodic grid pattern's stripes from the x axis: across
/// the major eigenvector of the structure tensor of central differences (wrapping).
double grid_stripe_angle(const GridPattern& grid) {
  const int n = grid.cells;
  const auto& t = grid.pattern.t;
  auto at = [&](int i, int j) {
    return static_cast<double>(t[static_cast<std::size_t>(((j + n) % n) * n + (i + n) % n)]);
  };
  Eigen::Matrix2d tensor = Eigen::Matrix2d::Zero();
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d g(at(i + 1, j) - at(i - 1, j), at(i, j + 1) - at(i, j - 1));
      tensor += g * g.transpose();
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(tensor);
  const Eigen::Vector2d across = solver.eigenvectors().col(1);
  double angle = std::atan2(across.y(), across.x()) * 180.0 / std::numbers::pi + 90.0;
  angle = std::fmod(angle + 360.0, 180.0);
  return angle;
}

/// Smallest difference of two line directions, degrees in [0, 90].
double line_angle_difference(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 180.0);
  return std::min(d, 180.0 - d);
}

TEST(GridAnisotropy, StripesFollowTheAskedAngleWithinTenDegrees) {
  // The same seed for both angles: an isotropic labyrinth cannot pass both. A periodic tile
  // only holds stripes whose wave vector is a whole number of cycles per tile, so the tile
  // spans ~14 wavelengths (the nearest such direction is then within a few degrees).
  for (const double angle : {30.0, 120.0}) {
    const System system = make_system("stripes",
                                      {{"domain", 100.0},
                                       {"anisotropy", 16.0},
                                       {"angle", angle},
                                       {"max_time", 30000.0},
                                       {"edges_per_wavelength", 6.0}},
                                      5);
    const GridPattern grid = grow_on_grid(system, 0, core::Progress::silent());
    const double measured = grid_stripe_angle(grid);
    ::testing::Test::RecordProperty("angle_asked_" + std::to_string(static_cast<int>(angle)),
                                    std::to_string(measured));
    EXPECT_LT(line_angle_difference(measured, angle), 10.0) << "asked " << angle;
  }
}

TEST(GridAnisotropy, TheAnisotropicStencilIsTheFivePointOneWhenIsotropic) {
  const DiffusionOperator plain = periodic_grid_operator(12, 0.5);
  const DiffusionOperator tensor = periodic_anisotropic_grid_operator(12, 0.5, 1.0, 0.7);
  EXPECT_LT((Eigen::MatrixXd(plain.stiffness) - Eigen::MatrixXd(tensor.stiffness)).norm(), 1e-12);
  EXPECT_GE(tensor.max_eigenvalue, plain.max_eigenvalue * (1.0 - 1e-12));
}

TEST(GridAnisotropy, TheStencilIsConsistentWithTheTensorAtEveryAngle) {
  // A plane wave u = cos(k·x) of a few cycles per tile: M⁻¹L u ≈ -(kᵀ T k) u.
  const int n = 96;
  const double h = 0.5, pi = std::numbers::pi;
  for (const double anisotropy : {4.0, 32.0}) {
    for (const double degrees : {0.0, 17.0, 30.0, 45.0, 100.0, 120.0, 163.0}) {
      const double angle = degrees * pi / 180.0;
      const DiffusionOperator op = periodic_anisotropic_grid_operator(n, h, anisotropy, angle);
      const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
      const Eigen::Matrix2d tensor =
          (anisotropy - 1.0) * d * d.transpose() + Eigen::Matrix2d::Identity();
      for (const auto& [m, q] :
           {std::pair{1, 0}, std::pair{0, 1}, std::pair{2, 1}, std::pair{-1, 2}}) {
        const Eigen::Vector2d k = 2.0 * pi / (n * h) * Eigen::Vector2d(m, q);
        Eigen::VectorXd u(n * n);
        for (int y = 0; y < n; ++y)
          for (int x = 0; x < n; ++x)
            u[y * n + x] = std::cos(k.x() * (x + 0.5) * h + k.y() * (y + 0.5) * h);
        const Eigen::VectorXd lu = (op.stiffness * u).cwiseQuotient(op.mass);
        const double expected = -k.dot(tensor * k);
        const double measured = lu.dot(u) / u.dot(u);
        EXPECT_NEAR(measured / expected, 1.0, 0.05)
            << anisotropy << " at " << degrees << "° for (" << m << ", " << q << ")";
      }
    }
  }
}

TEST(GridAnisotropy, TheStencilIsSymmetricWithZeroRowSumsAndBoundedSpectrum) {
  const DiffusionOperator op = periodic_anisotropic_grid_operator(16, 1.0, 8.0, 0.4);
  const Eigen::MatrixXd l(op.stiffness);
  EXPECT_LT((l - l.transpose()).norm(), 1e-12);
  EXPECT_LT(l.rowwise().sum().cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(l);
  // Negative semi-definite (diffusion never amplifies), and λmax's bound holds.
  EXPECT_LT(solver.eigenvalues().maxCoeff(), 1e-9);
  EXPECT_LE(-solver.eigenvalues().minCoeff(), op.max_eigenvalue * (1.0 + 1e-12));
}

}  // namespace
}  // namespace texgen::surfaces::rd
