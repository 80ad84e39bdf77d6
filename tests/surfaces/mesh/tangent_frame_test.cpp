// tangent_frame: the uv-derived basis the baker and renderer share (tangent along +u,
// bitangent along +v, handedness of mirrored uvs, orthonormal shading frames).

#include "texgen/surfaces/mesh/tangent_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "texgen/surfaces/mesh/generators.hpp"

namespace texgen::surfaces {
namespace {

void expect_near(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

void expect_orthonormal(const ShadingFrame& f) {
  const glm::dvec3 t(f.tangent), b(f.bitangent), n(f.normal);
  EXPECT_NEAR(glm::length(t), 1.0, 1e-6);
  EXPECT_NEAR(glm::length(b), 1.0, 1e-6);
  EXPECT_NEAR(glm::length(n), 1.0, 1e-6);
  EXPECT_NEAR(glm::dot(t, b), 0.0, 1e-6);
  EXPECT_NEAR(glm::dot(t, n), 0.0, 1e-6);
  EXPECT_NEAR(glm::dot(b, n), 0.0, 1e-6);
}

TEST(TangentFrame, TangentFollowsPlusUAndBitangentPlusV) {
  // A triangle in the plane z = 1 whose uvs are a scaled, rotated copy of x, y:
  // u grows along (1, 1, 0) / sqrt2 and v along (-1, 1, 0) / sqrt2, 0.5 uv units per unit.
  const glm::dvec3 p[3] = {{0.0, 0.0, 1.0}, {2.0, 0.0, 1.0}, {0.0, 3.0, 1.0}};
  glm::dvec2 uv[3];
  const double s = 0.5 / std::sqrt(2.0);
  for (int k = 0; k < 3; ++k) uv[k] = {s * (p[k].x + p[k].y), s * (p[k].y - p[k].x)};
  const FaceTangents t = triangle_tangents(p, uv);
  EXPECT_FALSE(t.degenerate_uvs);
  EXPECT_EQ(t.handedness, 1.0f);
  // d position / d u has length 1 / 0.5 = 2 along the u direction.
  expect_near(t.dp_du, glm::dvec3(std::sqrt(2.0), std::sqrt(2.0), 0.0), 1e-12);
  expect_near(t.dp_dv, glm::dvec3(-std::sqrt(2.0), std::sqrt(2.0), 0.0), 1e-12);
  const ShadingFrame f = shading_frame(glm::dvec3(0.0, 0.0, 1.0), t);
  expect_near(glm::dvec3(f.tangent), glm::dvec3(1.0, 1.0, 0.0) / std::sqrt(2.0), 1e-6);
  expect_near(glm::dvec3(f.bitangent), glm::dvec3(-1.0, 1.0, 0.0) / std::sqrt(2.0), 1e-6);
  expect_orthonormal(f);
}

TEST(TangentFrame, MirroredUvsHaveNegativeHandednessAndKeepBitangentAlongPlusV) {
  const glm::dvec3 p[3] = {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}};
  const glm::dvec2 uv[3] = {{1.0, 0.0}, {0.0, 0.0}, {1.0, 1.0}};  // u = 1 - x, v = y
  const FaceTangents t = triangle_tangents(p, uv);
  EXPECT_EQ(t.handedness, -1.0f);
  const ShadingFrame f = shading_frame(glm::dvec3(0.0, 0.0, 1.0), t);
  expect_near(glm::dvec3(f.tangent), glm::dvec3(-1.0, 0.0, 0.0), 1e-6);
  expect_near(glm::dvec3(f.bitangent), glm::dvec3(0.0, 1.0, 0.0), 1e-6);
  expect_orthonormal(f);
}

TEST(TangentFrame, ShadingFrameIsOrthonormalForTiltedNormals) {
  const glm::dvec3 p[3] = {{0.0, 0.0, 0.0}, {1.0, 0.2, 0.1}, {0.3, 1.0, -0.2}};
  const glm::dvec2 uv[3] = {{0.1, 0.1}, {0.5, 0.2}, {0.2, 0.7}};
  const FaceTangents t = triangle_tangents(p, uv);
  for (const glm::dvec3& normal :
       {glm::dvec3(0.0, 0.0, 1.0), glm::dvec3(0.3, -0.2, 0.9), glm::dvec3(-0.5, 0.5, 0.7)}) {
    const glm::dvec3 n = glm::normalize(normal);
    const ShadingFrame f = shading_frame(n, t);
    expect_orthonormal(f);
    expect_near(glm::dvec3(f.normal), n, 1e-6);
    // The tangent stays on the +u side, the bitangent on the +v side.
    EXPECT_GT(glm::dot(glm::dvec3(f.tangent), t.dp_du), 0.0);
    EXPECT_GT(glm::dot(glm::dvec3(f.bitangent), t.dp_dv), 0.0);
  }
}

TEST(TangentFrame, DegenerateUvsGiveAnOrthonormalFrameAroundTheFace) {
  const glm::dvec3 p[3] = {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}};  // normal -y
  const glm::dvec2 uv[3] = {{0.5, 0.5}, {0.5, 0.5}, {0.5, 0.5}};
  const FaceTangents t = triangle_tangents(p, uv);
  EXPECT_TRUE(t.degenerate_uvs);
  const ShadingFrame f = shading_frame(glm::dvec3(0.0, -1.0, 0.0), t);
  expect_orthonormal(f);
  EXPECT_TRUE(std::isfinite(f.tangent.x) && std::isfinite(f.bitangent.x));
}

TEST(TangentFrame, FaceTangentsReadTheMeshCornersAndUvs) {
  // The torus's uv u runs along the big circle, v around the tube.
  const SurfaceMesh torus = build_surface_mesh(make_torus(16, 8));
  for (const auto fh : torus.mesh.faces()) {
    const FaceTangents t = face_tangents(torus.mesh, fh);
    ASSERT_FALSE(t.degenerate_uvs);
    EXPECT_EQ(t.handedness, 1.0f);
    const auto c = torus.mesh.calc_face_centroid(fh);
    const glm::dvec3 centre(c[0], c[1], c[2]);
    // +u is counter-clockwise around z: along (-y, x, 0).
    const glm::dvec3 around(-centre.y, centre.x, 0.0);
    EXPECT_GT(glm::dot(glm::normalize(t.dp_du), glm::normalize(around)), 0.9) << fh.idx();
  }
}

}  // namespace
}  // namespace texgen::surfaces
