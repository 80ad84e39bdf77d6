// The direction field: follows its guide, is smooth, and its singularities obey
// Poincaré-Hopf (index sum = Euler characteristic on a closed surface).

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "texgen/core/error.hpp"
#include "texgen/surfaces/direction_field/direction_field.hpp"
#include "texgen/surfaces/mesh/generators.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"
#include "texgen/surfaces/remesh/remesh.hpp"

namespace texgen::surfaces {
namespace {

glm::dvec3 position(const TriMesh& mesh, int i) {
  const TriMesh::Point& p = mesh.point(TriMesh::VertexHandle(i));
  return {p[0], p[1], p[2]};
}

glm::dvec3 normal(const TriMesh& mesh, int i) {
  const TriMesh::Normal& n = mesh.normal(TriMesh::VertexHandle(i));
  return glm::normalize(glm::dvec3(n[0], n[1], n[2]));
}

TriMesh sphere() {
  return remesh_to_edge_length(build_surface_mesh(make_uv_sphere(24, 48)).mesh, 0.08).mesh;
}

TEST(DirectionField, FollowsTheAxisWhereItLiesInTheTangentPlane) {
  const TriMesh mesh = sphere();
  const DirectionField field = build_direction_field(mesh, {});
  int checked = 0;
  for (const TriMesh::VertexHandle v : mesh.vertices()) {
    const glm::dvec3 n = normal(mesh, v.idx());
    const glm::dvec3 d = field.direction[static_cast<std::size_t>(v.idx())];
    EXPECT_NEAR(glm::length(d), 1.0, 1e-9);
    EXPECT_NEAR(glm::dot(d, n), 0.0, 1e-9);
    if (std::abs(n.y) < 0.5) {  // well away from the poles, where +Y is nearly tangent
      const glm::dvec3 up = glm::normalize(glm::dvec3(0, 1, 0) - n * n.y);
      EXPECT_GT(glm::dot(d, up), std::cos(0.2)) << "vertex " << v.idx();
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(DirectionField, SingularitiesSumToTheEulerCharacteristic) {
  const TriMesh ball = sphere();
  for (int symmetry : {1, 2, 4}) {
    DirectionFieldOptions options;
    options.symmetry = symmetry;
    const DirectionField field = build_direction_field(ball, options);
    EXPECT_DOUBLE_EQ(std::abs(field.index_sum), 2.0) << "sphere, symmetry " << symmetry;
    EXPECT_GE(field.singular_faces, 1u);
  }
  const TriMesh ring = build_surface_mesh(make_torus(48, 24, 1.0, 0.35)).mesh;
  DirectionFieldOptions around;
  around.axis = {0.0, 0.0, 1.0};  // the torus' axis: the field can run without singularity
  const DirectionField field = build_direction_field(ring, around);
  EXPECT_DOUBLE_EQ(field.index_sum, 0.0);
}

TEST(DirectionField, ACurvatureGuideRunsAlongACylinder) {
  // A torus' least curvature direction near its outer equator runs around the big circle.
  const TriMesh ring = build_surface_mesh(make_torus(64, 32, 1.0, 0.3)).mesh;
  DirectionFieldOptions options;
  options.guide = DirectionGuide::curvature;
  options.symmetry = 2;
  options.smoothing = 0.01;
  const DirectionField field = build_direction_field(ring, options);
  EXPECT_FALSE(field.fell_back_to_axis);
  int checked = 0;
  for (const TriMesh::VertexHandle v : ring.vertices()) {
    const glm::dvec3 p = position(ring, v.idx());
    const double r = std::hypot(p.x, p.y);
    if (r < 1.25) continue;  // the outer side: saddle-free, strongly anisotropic
    const glm::dvec3 around = glm::normalize(glm::dvec3(-p.y, p.x, 0.0));
    EXPECT_GT(std::abs(glm::dot(field.direction[static_cast<std::size_t>(v.idx())], around)),
              std::cos(0.15))
        << "vertex " << v.idx();
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(DirectionField, AnUmbilicSurfaceFallsBackToTheAxis) {
  DirectionFieldOptions options;
  options.guide = DirectionGuide::curvature;
  const DirectionField field = build_direction_field(sphere(), options);
  EXPECT_TRUE(field.fell_back_to_axis);
}

TEST(DirectionField, RefusesBadOptions) {
  const TriMesh mesh = build_surface_mesh(make_cube()).mesh;
  DirectionFieldOptions options;
  options.symmetry = 3;
  EXPECT_THROW(build_direction_field(mesh, options), core::Error);
  options = {};
  options.axis = {0.0, 0.0, 0.0};
  EXPECT_THROW(build_direction_field(mesh, options), core::Error);
  options = {};
  options.smoothing = 0.0;
  EXPECT_THROW(build_direction_field(mesh, options), core::Error);
  EXPECT_THROW(parse_direction_guide("diagonal"), core::Error);
}

}  // namespace
}  // namespace texgen::surfaces
