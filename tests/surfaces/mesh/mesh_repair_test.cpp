// Repair: what it removes and welds, that uvs survive, and what it refuses.

#include "texgen/surfaces/mesh/repair.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "texgen/core/error.hpp"
#include "texgen/surfaces/mesh/generators.hpp"
#include "texgen/surfaces/mesh/info.hpp"

namespace texgen::surfaces {
namespace {

TEST(MeshRepair, DegenerateStripLosesItsDefectsAndNothingElse) {
  // Built, the strip holds its zero-area triangle and its duplicate (split onto three
  // vertex copies); the repeated-vertex triangle could not be built at all.
  SurfaceMesh mesh = build_surface_mesh(make_degenerate_strip(4));
  ASSERT_EQ(mesh.build.dropped_repeated_vertex_faces, 1u);
  ASSERT_EQ(mesh.build.non_manifold_faces, 1u);
  const RepairReport report = repair(mesh);
  EXPECT_EQ(report.welded_vertices, 3u);  // the duplicate's copies
  EXPECT_EQ(report.removed_degenerate_faces, 1u);
  EXPECT_EQ(report.removed_duplicate_faces, 1u);
  EXPECT_EQ(report.faces_before, 10u);
  EXPECT_EQ(report.faces_after, 8u);
  EXPECT_EQ(report.vertices_after, 10u);
  const MeshInfo info = inspect(mesh);
  EXPECT_EQ(info.degenerate_faces + info.duplicate_faces + info.non_manifold_faces, 0u);
  EXPECT_EQ(info.boundary_loops, 1u);
  EXPECT_EQ(info.genus, 0);
}

TEST(MeshRepair, WeldingATriangleSoupRestoresTheSphereAndItsSeams) {
  const RawMesh sphere = make_uv_sphere(8, 16);
  const MeshInfo original = inspect(sphere);
  SurfaceMesh soup = build_surface_mesh(make_soup(sphere));
  ASSERT_EQ(inspect(soup).components, sphere.face_count());
  const RepairReport report = repair(soup);
  EXPECT_EQ(report.welded_vertices, 3 * sphere.face_count() - sphere.positions.size());
  const MeshInfo info = inspect(soup);
  EXPECT_EQ(info.vertices, original.vertices);
  EXPECT_EQ(info.faces, original.faces);
  EXPECT_EQ(info.components, 1u);
  EXPECT_TRUE(info.closed());
  EXPECT_EQ(info.genus, 0);
  ASSERT_TRUE(soup.has_uvs);
  EXPECT_EQ(info.uv_seam_edges, original.uv_seam_edges);  // uvs stayed on their corners
}

TEST(MeshRepair, ToleranceWeldsNearlyCoincidentVerticesThatExactWeldingKeeps) {
  RawMesh soup = make_soup(make_cube(2.0));
  for (std::size_t i = 0; i < soup.positions.size(); ++i) {
    soup.positions[i].x += 1e-9 * static_cast<double>(i % 5);  // diagonal is ~3.5
  }
  SurfaceMesh exact = build_surface_mesh(soup);
  repair(exact);
  EXPECT_GT(exact.mesh.n_vertices(), 8u);

  SurfaceMesh close = build_surface_mesh(soup);
  RepairOptions options;
  options.weld_tolerance = 1e-6;
  const RepairReport report = repair(close, options);
  EXPECT_EQ(close.mesh.n_vertices(), 8u);
  EXPECT_EQ(report.welded_vertices, 24u - 8u);
  EXPECT_EQ(inspect(close).genus, 0);
}

TEST(MeshRepair, CleanMeshIsLeftAsItWas) {
  SurfaceMesh mesh = build_surface_mesh(make_torus(12, 8));
  const RepairReport report = repair(mesh);
  EXPECT_FALSE(report.changed());
  EXPECT_EQ(report.vertices_after, report.vertices_before);
  EXPECT_EQ(report.faces_after, report.faces_before);
  EXPECT_EQ(inspect(mesh).genus, 1);
}

TEST(MeshRepair, UnreferencedVerticesAreRemoved) {
  RawMesh raw = make_cube();
  raw.add_vertex({9, 9, 9});
  SurfaceMesh mesh = build_surface_mesh(raw);
  const RepairReport report = repair(mesh);
  EXPECT_EQ(report.removed_unreferenced_vertices, 1u);
  EXPECT_EQ(mesh.mesh.n_vertices(), 8u);
}

TEST(MeshRepair, KeepsZeroAreaFacesWhenAskedTo) {
  SurfaceMesh mesh = build_surface_mesh(make_degenerate_strip(3));
  RepairOptions options;
  options.drop_degenerate_faces = false;
  const RepairReport report = repair(mesh, options);
  EXPECT_EQ(report.removed_degenerate_faces, 0u);
  EXPECT_EQ(inspect(mesh).degenerate_faces, 1u);
}

TEST(MeshRepair, RefusesNonFiniteCoordinates) {
  RawMesh raw = make_cube();
  raw.positions[2].y = std::numeric_limits<double>::quiet_NaN();
  SurfaceMesh mesh = build_surface_mesh(raw);
  EXPECT_THROW(repair(mesh), core::Error);
}

TEST(MeshRepair, RefusesToLeaveNothing) {
  RawMesh raw;
  for (int i = 0; i < 3; ++i) raw.add_vertex({static_cast<double>(i), 0, 0});
  raw.add_face({0, 1, 2});  // collinear
  raw.source = "flat";
  SurfaceMesh mesh = build_surface_mesh(raw);
  try {
    repair(mesh);
    FAIL() << "an all-degenerate mesh was repaired into nothing";
  } catch (const core::Error& e) {
    EXPECT_EQ(e.subject(), "flat");
    EXPECT_NE(e.reason().find("nothing"), std::string::npos);
  }
}

TEST(MeshRepair, RejectsAToleranceOutsideItsRange) {
  SurfaceMesh mesh = build_surface_mesh(make_cube());
  RepairOptions options;
  options.weld_tolerance = 0.5;
  EXPECT_THROW(repair(mesh, options), core::Error);
  options.weld_tolerance = -1.0;
  EXPECT_THROW(repair(mesh, options), core::Error);
}

}  // namespace
}  // namespace texgen::surfaces
