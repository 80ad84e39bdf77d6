// Inspection on hand-built face lists: each defect and topological count on its own, and
// boundary loops checked against OpenMesh's own boundary walk.

#include "texgen/surfaces/mesh/info.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>

#include "surfaces_test_support.hpp"
#include "texgen/surfaces/mesh/generators.hpp"

namespace texgen::surfaces {
namespace {

RawMesh tetrahedron() {
  RawMesh raw;
  raw.add_vertex({0, 0, 0});
  raw.add_vertex({1, 0, 0});
  raw.add_vertex({0, 1, 0});
  raw.add_vertex({0, 0, 1});
  raw.add_face({0, 2, 1});
  raw.add_face({0, 1, 3});
  raw.add_face({1, 2, 3});
  raw.add_face({2, 0, 3});
  return raw;
}

// A ring of `n` quads whose ends are glued with a half twist.
RawMesh moebius_strip(std::uint32_t n) {
  RawMesh raw;
  for (std::uint32_t i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    const double half = a / 2.0;
    for (const double w : {-0.3, 0.3}) {
      const double r = 1.0 + w * std::cos(half);
      raw.add_vertex({r * std::cos(a), r * std::sin(a), w * std::sin(half)});
    }
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t a = 2 * i, b = 2 * i + 1;
    // The last quad meets the first one upside down.
    const std::uint32_t c = i + 1 < n ? 2 * (i + 1) + 1 : 0;
    const std::uint32_t d = i + 1 < n ? 2 * (i + 1) : 1;
    raw.add_face({a, d, c, b});
  }
  return raw;
}

TEST(MeshInfo, TetrahedronIsClosedGenusZero) {
  const MeshInfo info = inspect(tetrahedron());
  EXPECT_EQ(info.vertices, 4u);
  EXPECT_EQ(info.edges, 6u);
  EXPECT_EQ(info.euler_characteristic, 2);
  EXPECT_EQ(info.genus, 0);
  EXPECT_TRUE(info.closed());
  EXPECT_EQ(info.inconsistently_oriented_edges, 0u);
  EXPECT_EQ(info.non_manifold_faces, 0u);
}

TEST(MeshInfo, FlippedFaceIsReportedButTheSurfaceStaysOrientable) {
  RawMesh raw = tetrahedron();
  std::swap(raw.corner_vertices[0], raw.corner_vertices[1]);  // flip face 0
  const MeshInfo info = inspect(raw);
  EXPECT_EQ(info.inconsistently_oriented_edges, 3u);
  ASSERT_EQ(info.component_details.size(), 1u);
  EXPECT_TRUE(info.component_details[0].orientable);
  EXPECT_EQ(info.genus, 0);
  EXPECT_GE(info.non_manifold_faces, 1u);  // OpenMesh refuses a face against its neighbours
}

TEST(MeshInfo, MoebiusStripIsNotOrientableAndHasNoGenus) {
  const MeshInfo info = inspect(moebius_strip(12));
  EXPECT_EQ(info.components, 1u);
  EXPECT_EQ(info.boundary_loops, 1u);
  EXPECT_EQ(info.euler_characteristic, 0);
  EXPECT_FALSE(info.component_details[0].orientable);
  EXPECT_FALSE(info.genus.has_value());
}

TEST(MeshInfo, BowtieHasOneNonManifoldVertex) {
  RawMesh raw;
  raw.add_vertex({0, 0, 0});
  raw.add_vertex({1, 1, 0});
  raw.add_vertex({-1, 1, 0});
  raw.add_vertex({1, -1, 0});
  raw.add_vertex({-1, -1, 0});
  raw.add_face({0, 1, 2});
  raw.add_face({0, 4, 3});
  const MeshInfo info = inspect(raw);
  EXPECT_EQ(info.non_manifold_vertices, 1u);
  EXPECT_EQ(info.non_manifold_edges, 0u);
  EXPECT_EQ(info.components, 1u);
  EXPECT_EQ(info.boundary_loops, 2u);
  EXPECT_FALSE(info.genus.has_value());
}

TEST(MeshInfo, DuplicateFacesCountWhateverTheirOrientation) {
  RawMesh raw = tetrahedron();
  raw.add_face({0, 2, 1});  // same as face 0
  raw.add_face({1, 2, 0});  // face 0 rotated: same face
  raw.add_face({0, 1, 2});  // face 0 reversed
  EXPECT_EQ(inspect(raw).duplicate_faces, 3u);
}

TEST(MeshInfo, DegenerateFacesAreZeroAreaOrRepeatedVertex) {
  RawMesh raw = tetrahedron();
  const std::uint32_t mid = raw.add_vertex({0.5, 0, 0});  // on edge 0-1
  raw.add_face({0, mid, 1});                              // collinear: zero area
  raw.add_face({0, 0, 3});                                // repeated vertex
  const MeshInfo info = inspect(raw);
  EXPECT_EQ(info.degenerate_faces, 2u);
}

TEST(MeshInfo, NonFiniteVerticesAreCountedAndLeftOutOfTheBox) {
  RawMesh raw = tetrahedron();
  raw.positions[3].z = std::numeric_limits<double>::quiet_NaN();
  raw.add_vertex({std::numeric_limits<double>::infinity(), 0, 0});
  const MeshInfo info = inspect(raw);
  EXPECT_EQ(info.non_finite_vertices, 2u);
  EXPECT_EQ(info.unreferenced_vertices, 1u);
  EXPECT_EQ(info.bbox_max, glm::dvec3(1, 1, 0));
}

TEST(MeshInfo, SeparateShapesAreSeparateComponentsWithTheirOwnGenus) {
  RawMesh raw = make_torus(8, 6);
  const RawMesh sphere = make_uv_sphere(4, 6);
  const auto offset = static_cast<std::uint32_t>(raw.positions.size());
  for (const glm::dvec3& p : sphere.positions) raw.add_vertex(p + glm::dvec3(5, 0, 0));
  for (std::size_t f = 0; f < sphere.face_count(); ++f) {
    std::vector<std::uint32_t> face;
    for (const std::uint32_t v : sphere.face(f)) face.push_back(v + offset);
    raw.add_face(face, sphere.face_uvs(f));
  }
  const MeshInfo info = inspect(raw);
  ASSERT_EQ(info.components, 2u);
  EXPECT_EQ(info.component_details[0].genus, 1);
  EXPECT_EQ(info.component_details[1].genus, 0);
  EXPECT_EQ(info.genus, 1);
  EXPECT_EQ(info.euler_characteristic, 2);
}

TEST(MeshInfo, BoundaryLoopsAgreeWithOpenMeshsBoundaryWalk) {
  for (const RawMesh& raw : {make_sphere_with_hole(10, 12, 3), make_degenerate_strip(5),
                             make_soup(make_cube()), make_uv_sphere(5, 7)}) {
    const SurfaceMesh surface = build_surface_mesh(raw);
    EXPECT_EQ(inspect(surface).boundary_loops, testing::openmesh_boundary_loops(surface.mesh))
        << raw.source;
  }
}

TEST(MeshInfo, JsonHoldsEveryCountAndNullForAnUndefinedGenus) {
  const nlohmann::json j = inspect(make_nonmanifold_fan(4));
  EXPECT_EQ(j.at("faces"), 4);
  EXPECT_EQ(j.at("non_manifold_edges"), 1);
  EXPECT_TRUE(j.at("genus").is_null());
  EXPECT_EQ(j.at("component_details").size(), 1u);
  EXPECT_EQ(j.at("bbox_min").size(), 3u);
  EXPECT_FALSE(j.at("closed"));
}

}  // namespace
}  // namespace texgen::surfaces
