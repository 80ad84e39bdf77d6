// Generated meshes: their counts, topology, uv seams and orientation.

#include "texgen/surfaces/mesh/generators.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "surfaces_test_support.hpp"
#include "texgen/core/error.hpp"
#include "texgen/surfaces/mesh/info.hpp"

namespace texgen::surfaces {
namespace {

glm::dvec3 to_glm(const TriMesh::Point& p) {
  return {p[0], p[1], p[2]};
}

// Every face's normal points away from the origin (true for star-shaped closed meshes).
void expect_outward(const SurfaceMesh& surface) {
  const TriMesh& mesh = surface.mesh;
  for (const auto fh : mesh.faces()) {
    glm::dvec3 centroid(0.0);
    for (const auto vh : mesh.fv_range(fh)) centroid += to_glm(mesh.point(vh)) / 3.0;
    ASSERT_GT(glm::dot(to_glm(mesh.normal(fh)), centroid), 0.0) << "face " << fh.idx();
  }
}

TEST(MeshGenerators, UvSphereIsAClosedGenusZeroSurface) {
  const RawMesh raw = make_uv_sphere(16, 32);
  const MeshInfo info = inspect(raw);
  EXPECT_EQ(info.vertices, 2u + 15u * 32u);
  EXPECT_EQ(info.faces, 2u * 32u * 15u);
  EXPECT_EQ(info.components, 1u);
  EXPECT_EQ(info.boundary_loops, 0u);
  EXPECT_EQ(info.euler_characteristic, 2);
  EXPECT_EQ(info.genus, 0);
  EXPECT_EQ(info.degenerate_faces + info.duplicate_faces + info.non_manifold_edges, 0u);
  EXPECT_NEAR(info.bbox_max.z, 1.0, 1e-12);
}

TEST(MeshGenerators, UvSphereSeamsAreTheMeridianAndThePoleFans) {
  const MeshInfo info = inspect(make_uv_sphere(16, 32));
  ASSERT_TRUE(info.has_uvs);
  // Each pole triangle has its own pole uv, so all pole edges are seams, plus the
  // meridian u = 0 | 1 between the two first rings and the last ones.
  EXPECT_EQ(info.uv_seam_edges, 2u * 32u + (16u - 2u));
}

TEST(MeshGenerators, UvSphereBuildsWithoutLosingAnythingAndFacesOutward) {
  const SurfaceMesh surface = build_surface_mesh(make_uv_sphere(8, 12));
  EXPECT_EQ(surface.mesh.n_vertices(), 2u + 7u * 12u);
  EXPECT_EQ(surface.mesh.n_faces(), 2u * 12u * 7u);
  EXPECT_EQ(surface.build.non_manifold_faces, 0u);
  EXPECT_EQ(inspect(surface).genus, 0);
  expect_outward(surface);
}

TEST(MeshGenerators, TorusHasGenusOne) {
  const MeshInfo info = inspect(make_torus(32, 16));
  EXPECT_EQ(info.vertices, 32u * 16u);
  EXPECT_EQ(info.faces, 2u * 32u * 16u);
  EXPECT_EQ(info.components, 1u);
  EXPECT_TRUE(info.closed());
  EXPECT_EQ(info.euler_characteristic, 0);
  EXPECT_EQ(info.genus, 1);
  EXPECT_EQ(info.uv_seam_edges, 32u + 16u);  // one seam circle each way
}

TEST(MeshGenerators, CubeIsSixQuadsThatBuildIntoTwelveOutwardTriangles) {
  const RawMesh raw = make_cube();
  const MeshInfo info = inspect(raw);
  EXPECT_EQ(info.vertices, 8u);
  EXPECT_EQ(info.faces, 6u);
  EXPECT_EQ(info.triangles, 12u);
  EXPECT_EQ(info.edges, 12u);
  EXPECT_EQ(info.genus, 0);
  EXPECT_TRUE(info.closed());
  const SurfaceMesh surface = build_surface_mesh(raw);
  EXPECT_EQ(surface.mesh.n_faces(), 12u);
  EXPECT_EQ(surface.mesh.n_vertices(), 8u);
  EXPECT_EQ(inspect(surface).genus, 0);
  expect_outward(surface);
}

TEST(MeshGenerators, SphereWithHoleHasOneBoundaryLoop) {
  const MeshInfo info = inspect(make_sphere_with_hole(16, 32, 2));
  EXPECT_EQ(info.vertices, 1u + 14u * 32u);
  EXPECT_EQ(info.unreferenced_vertices, 0u);
  EXPECT_EQ(info.faces, 32u + 2u * 32u * 13u);
  EXPECT_EQ(info.boundary_loops, 1u);
  EXPECT_EQ(info.boundary_edges, 32u);
  EXPECT_EQ(info.euler_characteristic, 1);
  EXPECT_EQ(info.genus, 0);
}

TEST(MeshGenerators, NonManifoldFanHasOneEdgeWithThreeFaces) {
  const RawMesh raw = make_nonmanifold_fan(3);
  ::testing::internal::CaptureStderr();
  const MeshInfo info = inspect(raw);  // builds the TriMesh too
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << "OpenMesh's complaints leaked";
  EXPECT_EQ(info.vertices, 5u);
  EXPECT_EQ(info.faces, 3u);
  EXPECT_EQ(info.non_manifold_edges, 1u);
  // Every fin runs along 0 -> 1, so OpenMesh has room for the first one only.
  EXPECT_EQ(info.non_manifold_faces, 2u);
  ASSERT_EQ(info.component_details.size(), 1u);
  EXPECT_FALSE(info.component_details[0].manifold);
  EXPECT_FALSE(info.genus.has_value());
}

TEST(MeshGenerators, DegenerateStripCarriesItsThreeDefects) {
  const MeshInfo info = inspect(make_degenerate_strip(4));
  EXPECT_EQ(info.vertices, 10u);
  EXPECT_EQ(info.faces, 2u * 4u + 3u);
  EXPECT_EQ(info.degenerate_faces, 2u);  // zero area + repeated vertex
  EXPECT_EQ(info.duplicate_faces, 1u);
}

TEST(MeshGenerators, SoupGivesEveryFaceItsOwnVertices) {
  const RawMesh soup = make_soup(make_cube());
  const MeshInfo info = inspect(soup);
  EXPECT_EQ(info.vertices, 24u);
  EXPECT_EQ(info.components, 6u);
  EXPECT_TRUE(info.has_uvs);
}

TEST(MeshGenerators, RejectSizesOutsideTheirRange) {
  EXPECT_THROW(make_uv_sphere(1, 8), core::Error);
  EXPECT_THROW(make_uv_sphere(4, 2), core::Error);
  EXPECT_THROW(make_torus(8, 8, 0.5, 0.5), core::Error);
  EXPECT_THROW(make_cube(0.0), core::Error);
  EXPECT_THROW(make_sphere_with_hole(8, 8, 0), core::Error);
  EXPECT_THROW(make_sphere_with_hole(8, 8, 8), core::Error);
  EXPECT_THROW(make_nonmanifold_fan(2), core::Error);
  EXPECT_THROW(make_degenerate_strip(1), core::Error);
}

}  // namespace
}  // namespace texgen::surfaces
