// Anisotropic diffusion on a mesh: stripes follow the direction asked for (issue: within 10
// degrees), measured by the pattern's structure tensor over the simulation mesh.

#include <gtest/gtest.h>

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

TEST(MeshAnisotropy, ThePeriodicGridRefusesAnisotropy) {
  const System system = make_system("stripes", {{"anisotropy", 4.0}}, 1);
  EXPECT_THROW(grow_on_grid(system, 1, core::Progress::silent(), 0), core::Error);
}

}  // namespace
}  // namespace texgen::surfaces::rd
