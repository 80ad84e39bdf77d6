// remesh_to_edge_length(): refining the icosahedron, coarsening a fine sphere, keeping a
// square's boundary, refusing bad targets, and the bunny (when the shared data is there).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "remesh/remesh_test_meshes.hpp"
#include "surfaces_test_support.hpp"
#include "texgen/core/error.hpp"
#include "texgen/surfaces/closest_point/point_triangle.hpp"
#include "texgen/surfaces/closest_point/surface_locator.hpp"
#include "texgen/surfaces/io/import.hpp"
#include "texgen/surfaces/remesh/remesh.hpp"

namespace texgen::surfaces {
namespace {

using testing::position;

/// Largest distance of `result`'s vertices to the triangles of `original`, by brute force.
double max_distance_brute_force(const TriMesh& result, const TriMesh& original) {
  double worst = 0.0;
  for (const auto vh : result.vertices()) {
    const glm::dvec3 p = position(result, vh);
    double best = std::numeric_limits<double>::infinity();
    for (const auto fh : original.faces()) {
      glm::dvec3 c[3];
      int k = 0;
      for (const auto fv : original.fv_range(fh)) c[k++] = position(original, fv);
      best = std::min(best, glm::length(closest_point_on_triangle(p, c[0], c[1], c[2]).point - p));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

double max_distance(const TriMesh& result, const SurfaceLocator& original) {
  double worst = 0.0;
  for (const auto vh : result.vertices()) {
    worst = std::max(worst, original.closest(position(result, vh)).distance);
  }
  return worst;
}

/// The checks every remesh must pass: edge lengths near h and, for closed surfaces (the
/// estimate counts no boundary), a vertex count near the estimate.
void expect_isotropic(const RemeshResult& r, double h, bool closed = true) {
  const RemeshReport& report = r.report;
  EXPECT_EQ(report.output_vertices, r.mesh.n_vertices());
  EXPECT_EQ(report.output_faces, r.mesh.n_faces());
  EXPECT_NEAR(report.mean_edge, h, 0.15 * h);
  EXPECT_GE(report.fraction_within, 0.9);
  if (closed) {
    EXPECT_NEAR(static_cast<double>(r.mesh.n_vertices()),
                static_cast<double>(report.estimated_vertices),
                0.25 * static_cast<double>(report.estimated_vertices));
  }
  for (const auto vh : r.mesh.vertices()) EXPECT_FALSE(r.mesh.is_isolated(vh));
}

TEST(Remesh, RefinesTheIcosahedron) {
  const TriMesh ico = build_surface_mesh(testing::icosahedron()).mesh;
  const double h = 0.05;
  const RemeshResult r = remesh_to_edge_length(ico, h);
  expect_isotropic(r, h);
  EXPECT_EQ(r.report.input_vertices, 12u);
  EXPECT_EQ(r.report.input_faces, 20u);
  EXPECT_EQ(r.report.decimated_vertices, 0u);
  EXPECT_EQ(r.report.iterations, 5);
  EXPECT_LT(max_distance_brute_force(r.mesh, ico), 1e-3);
  // Closed genus 0 stays so: V - E + F = 2.
  EXPECT_EQ(static_cast<long>(r.mesh.n_vertices()) - static_cast<long>(r.mesh.n_edges()) +
                static_cast<long>(r.mesh.n_faces()),
            2);
  EXPECT_EQ(testing::openmesh_boundary_loops(r.mesh), 0u);
}

TEST(Remesh, CoarsensAFineSphere) {
  const TriMesh fine = build_surface_mesh(testing::subdivided_sphere(5)).mesh;  // 10242 vertices
  const double h = 0.15;
  const RemeshResult r = remesh_to_edge_length(fine, h);
  expect_isotropic(r, h);
  EXPECT_GT(r.report.decimated_vertices, 0u);  // the mean edge (~0.02) is far below h/2
  EXPECT_LT(r.mesh.n_vertices(), fine.n_vertices() / 10);
  EXPECT_LT(max_distance(r.mesh, SurfaceLocator(fine)), 1e-3);
  EXPECT_EQ(static_cast<long>(r.mesh.n_vertices()) - static_cast<long>(r.mesh.n_edges()) +
                static_cast<long>(r.mesh.n_faces()),
            2);
}

TEST(Remesh, CoarsensWithoutTheDecimater) {
  // A mean edge of ~0.075 is not below h/2 = 0.06: only collapses coarsen.
  const TriMesh fine = build_surface_mesh(testing::subdivided_sphere(4)).mesh;  // 2562 vertices
  const double h = 0.12;
  RemeshOptions options;
  options.decimate_fine_input = false;
  const RemeshResult r = remesh_to_edge_length(fine, h, options);
  expect_isotropic(r, h);
  EXPECT_EQ(r.report.decimated_vertices, 0u);
  EXPECT_LT(r.mesh.n_vertices(), fine.n_vertices() / 2);
  EXPECT_LT(max_distance(r.mesh, SurfaceLocator(fine)), 1e-3);
}

TEST(Remesh, SquareKeepsItsBoundary) {
  const TriMesh square = build_surface_mesh(testing::unit_square(3)).mesh;
  const double h = 0.05;
  const RemeshResult r = remesh_to_edge_length(square, h);
  // The boundary is only split (to 5/6 h here), so the square has more vertices than the
  // estimate's closed-surface count.
  expect_isotropic(r, h, false);
  double area = 0.0;
  for (const auto fh : r.mesh.faces()) {
    glm::dvec3 c[3];
    int k = 0;
    for (const auto fv : r.mesh.fv_range(fh)) c[k++] = position(r.mesh, fv);
    const glm::dvec3 n = glm::cross(c[1] - c[0], c[2] - c[0]);
    EXPECT_GT(n.z, 0.0);  // no face flipped
    area += 0.5 * glm::length(n);
  }
  EXPECT_NEAR(area, 1.0, 0.01);
  EXPECT_EQ(testing::openmesh_boundary_loops(r.mesh), 1u);
  std::size_t on_border = 0;
  for (const auto vh : r.mesh.vertices()) {
    const glm::dvec3 p = position(r.mesh, vh);
    EXPECT_LE(std::abs(p.z), 1e-12);
    EXPECT_GE(std::min(p.x, p.y), -1e-12);
    EXPECT_LE(std::max(p.x, p.y), 1.0 + 1e-12);
    if (!r.mesh.is_boundary(vh)) continue;
    ++on_border;
    const double border = std::min({p.x, p.y, 1.0 - p.x, 1.0 - p.y});
    EXPECT_LE(std::abs(border), 1e-12) << p.x << ' ' << p.y;
  }
  EXPECT_GE(on_border, 4u * 15u);  // 4 sides of length 1 split to at most 4/3 h
}

/// The unit disk as a polar grid: `rings` rings of `segments` vertices around the centre, so
/// its boundary circle is sampled far finer than a coarse target.
TriMesh polar_disk(int rings, int segments) {
  TriMesh mesh;
  std::vector<TriMesh::VertexHandle> v{mesh.add_vertex(TriMesh::Point(0.0, 0.0, 0.0))};
  for (int r = 1; r <= rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const double angle = 2.0 * M_PI * s / segments, radius = static_cast<double>(r) / rings;
      v.push_back(
          mesh.add_vertex(TriMesh::Point(radius * std::cos(angle), radius * std::sin(angle), 0.0)));
    }
  }
  auto at = [&](int r, int s) { return v[r == 0 ? 0 : 1 + (r - 1) * segments + s % segments]; };
  for (int s = 0; s < segments; ++s) mesh.add_face(at(0, 0), at(1, s), at(1, s + 1));
  for (int r = 1; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      mesh.add_face(at(r, s), at(r + 1, s), at(r + 1, s + 1));
      mesh.add_face(at(r, s), at(r + 1, s + 1), at(r, s + 1));
    }
  }
  return mesh;
}

TEST(Remesh, AFinelySampledBoundaryIsCoarsenedAlongItself) {
  const TriMesh disk = polar_disk(10, 400);  // boundary edges of 0.016, target 0.1
  const double h = 0.1;
  const RemeshResult r = remesh_to_edge_length(disk, h);
  std::size_t boundary = 0, boundary_edges = 0, near_h = 0;
  for (const auto vh : r.mesh.vertices()) {
    if (!r.mesh.is_boundary(vh)) continue;
    ++boundary;
    // A boundary vertex stays on the input's boundary polygon (radius 1 at its vertices,
    // cos(π/400) between them).
    EXPECT_NEAR(glm::length(position(r.mesh, vh)), 1.0, 1e-4);
  }
  for (const auto eh : r.mesh.edges()) {
    if (!r.mesh.is_boundary(eh)) continue;
    const double length = r.mesh.calc_edge_length(eh);
    ++boundary_edges;
    near_h += length >= 0.5 * h && length <= 1.5 * h ? 1 : 0;
    // A leftover short edge is one whose merge would exceed 4/3 h on either side.
    EXPECT_GE(length, 0.25 * h);
  }
  // 2π / h ≈ 63 edges of about h, not the input's 400 of h / 6.
  EXPECT_GE(boundary, 45u);
  EXPECT_LE(boundary, 80u);
  EXPECT_GE(near_h, 0.9 * static_cast<double>(boundary_edges));
  EXPECT_EQ(testing::openmesh_boundary_loops(r.mesh), 1u);
  // With boundary_tolerance 0 the boundary keeps every input vertex.
  RemeshOptions keep;
  keep.boundary_tolerance = 0.0;
  std::size_t kept = 0;
  const RemeshResult k = remesh_to_edge_length(disk, h, keep);
  for (const auto vh : k.mesh.vertices()) kept += k.mesh.is_boundary(vh) ? 1 : 0;
  EXPECT_EQ(kept, 400u);
  RemeshOptions bad;
  bad.boundary_tolerance = 2.0;
  EXPECT_THROW(remesh_to_edge_length(disk, h, bad), core::Error);
}

TEST(Remesh, RefusesBadTargets) {
  const TriMesh ico = build_surface_mesh(testing::icosahedron()).mesh;
  for (const double h : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(remesh_to_edge_length(ico, h), core::Error) << h;
  }
  try {
    remesh_to_edge_length(ico, 1e-4);  // about 4.4e8 vertices
    FAIL() << "a target needing 4e8 vertices was accepted";
  } catch (const core::Error& e) {
    EXPECT_EQ(e.subject(), "remesh");
    EXPECT_NE(e.reason().find("would need about"), std::string::npos) << e.reason();
  }
  RemeshOptions small;
  small.max_vertices = 100;
  EXPECT_THROW(remesh_to_edge_length(ico, 0.05, small), core::Error);
  RemeshOptions rounds;
  rounds.iterations = 0;
  EXPECT_THROW(remesh_to_edge_length(ico, 0.05, rounds), core::Error);
  EXPECT_THROW(remesh_to_edge_length(TriMesh(), 0.05), core::Error);
}

TEST(Remesh, DropsIsolatedVerticesAndReports) {
  TriMesh ico = build_surface_mesh(testing::icosahedron()).mesh;
  ico.add_vertex(TriMesh::Point(5.0, 5.0, 5.0));
  const RemeshResult r = remesh_to_edge_length(ico, 0.3);
  EXPECT_EQ(r.report.input_vertices, 12u);
  for (const auto vh : r.mesh.vertices()) EXPECT_LT(position(r.mesh, vh).x, 2.0);
  const nlohmann::json j = r.report.to_json();
  for (const char* key : {"input_vertices", "input_faces", "estimated_vertices", "output_vertices",
                          "output_faces", "target_edge", "mean_edge", "min_edge", "max_edge",
                          "fraction_within", "iterations", "seconds"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["output_vertices"].get<std::size_t>(), r.mesh.n_vertices());
}

TEST(Remesh, IsDeterministic) {
  const TriMesh ico = build_surface_mesh(testing::icosahedron()).mesh;
  const RemeshResult a = remesh_to_edge_length(ico, 0.1);
  const RemeshResult b = remesh_to_edge_length(ico, 0.1);
  ASSERT_EQ(a.mesh.n_vertices(), b.mesh.n_vertices());
  for (const auto vh : a.mesh.vertices()) {
    ASSERT_EQ(a.mesh.point(vh), b.mesh.point(vh));
  }
}

TEST(RemeshShared, BunnyToTenThousandVertices) {
  const auto path = testing::shared_meshes_dir() / "stanford-bunny.obj";
  if (!std::filesystem::exists(path)) {
    GTEST_SKIP() << "no shared test data at " << path << " (CI has it)";
  }
  const TriMesh bunny = import_mesh(path).mesh;
  // h for 10,000 vertices from the estimate's formula.
  const double h = std::sqrt(estimated_remesh_vertices(bunny, 1.0) / 10000.0);
  const RemeshResult r = remesh_to_edge_length(bunny, h);
  EXPECT_NEAR(static_cast<double>(r.mesh.n_vertices()), 10000.0, 2500.0);
  EXPECT_NEAR(r.report.mean_edge, h, 0.15 * h);
  EXPECT_GE(r.report.fraction_within, 0.9);
  EXPECT_LT(max_distance(r.mesh, SurfaceLocator(bunny)), 1e-9);
  EXPECT_EQ(testing::openmesh_boundary_loops(r.mesh), testing::openmesh_boundary_loops(bunny));
}

}  // namespace
}  // namespace texgen::surfaces
