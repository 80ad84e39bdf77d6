// Displaced meshes: refinement only where the map has detail, conforming (closed meshes stay
// closed), uvs kept, one displacement per vertex along its normal, and an honest report.

#include "texgen/surfaces/displacement/displaced_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "surfaces_test_support.hpp"
#include "texgen/core/error.hpp"
#include "texgen/surfaces/mesh/generators.hpp"
#include "texgen/surfaces/mesh/info.hpp"

namespace texgen::surfaces {
namespace {

glm::dvec3 to_glm(const TriMesh::Point& p) {
  return {p[0], p[1], p[2]};
}

/// `n` x `n` cells over [0,1]^2 in z = 0 (normal +z), uv = (x, y), two triangles per cell.
SurfaceMesh flat_grid(int n) {
  RawMesh raw;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) raw.add_vertex({double(i) / n, double(j) / n, 0.0});
  }
  auto id = [n](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  auto uv = [&](std::uint32_t v) { return glm::dvec2(raw.positions[v].x, raw.positions[v].y); };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const std::vector<std::uint32_t> a{id(i, j), id(i + 1, j), id(i + 1, j + 1)};
      const std::vector<std::uint32_t> b{id(i, j), id(i + 1, j + 1), id(i, j + 1)};
      const std::vector<glm::dvec2> ua{uv(a[0]), uv(a[1]), uv(a[2])};
      const std::vector<glm::dvec2> ub{uv(b[0]), uv(b[1]), uv(b[2])};
      raw.add_face(a, ua);
      raw.add_face(b, ub);
    }
  }
  return build_surface_mesh(raw);
}

/// A one-channel float map with f(u, v) at every texel centre (row 0 at v = 1).
OIIO::ImageBuf make_map(int width, int height, const std::function<double(double, double)>& f) {
  std::vector<float> values;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      values.push_back(static_cast<float>(f((x + 0.5) / width, 1.0 - (y + 0.5) / height)));
    }
  }
  OIIO::ImageBuf map(OIIO::ImageSpec(width, height, 1, OIIO::TypeDesc::FLOAT));
  map.set_pixels(map.roi(), OIIO::TypeDesc::FLOAT, values.data());
  return map;
}

/// 0 for u < 0.55, a smooth bump of height 0.05 around (0.75, 0.5).
double bump(double u, double v) {
  const double r2 = ((u - 0.75) * (u - 0.75) + (v - 0.5) * (v - 0.5)) / (0.2 * 0.2);
  return r2 < 1.0 ? 0.05 * (1.0 - r2) * (1.0 - r2) : 0.0;
}

double face_area(const TriMesh& mesh, TriMesh::FaceHandle fh) {
  glm::dvec3 p[3];
  int k = 0;
  for (const auto vh : mesh.fv_range(fh)) p[k++] = to_glm(mesh.point(vh));
  return 0.5 * glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
}

TEST(DisplacedMesh, BumpOnHalfAGridRefinesOnlyUnderTheBump) {
  const SurfaceMesh grid = flat_grid(8);
  const OIIO::ImageBuf map = make_map(128, 128, bump);
  DisplaceOptions options;
  options.target_edge_length = 1e-3;
  options.tolerance = 5e-4;
  DisplaceReport report;
  const SurfaceMesh out = displace_mesh(grid, map, options, &report);
  const TriMesh& mesh = out.mesh;

  EXPECT_EQ(report.input_triangles, 128u);
  EXPECT_EQ(report.output_triangles, mesh.n_faces());
  EXPECT_GT(report.output_triangles, 4 * report.input_triangles);
  EXPECT_LE(report.max_error_estimate, options.tolerance);
  EXPECT_FALSE(report.triangle_budget_reached);
  EXPECT_GE(report.unrefined_area_fraction, 0.4);
  EXPECT_LT(report.unrefined_area_fraction, 0.75);
  EXPECT_NE(report.reason.find("% of the surface needed no refinement"), std::string::npos);
  EXPECT_NE(report.reason.find("128 -> " + std::to_string(mesh.n_faces())), std::string::npos);

  double smallest = std::numeric_limits<double>::infinity();
  for (const auto fh : mesh.faces()) {
    const double area = face_area(mesh, fh);
    smallest = std::min(smallest, area);
    glm::dvec3 c(0.0);
    for (const auto vh : mesh.fv_range(fh)) c += to_glm(mesh.point(vh)) / 3.0;
    // Away from the bump (u >= 0.55) and the conforming splits beside it (one cell of width
    // 0.125), the input triangles (area 1/128) are untouched.
    if (c.x < 0.36) {
      EXPECT_NEAR(area, 1.0 / 128.0, 1e-15) << "centroid " << c.x << ", " << c.y;
    }
  }
  // Adaptive: far fewer triangles than a uniform mesh of the smallest triangle size.
  EXPECT_LT(static_cast<double>(mesh.n_faces()), 0.5 / smallest);

  for (const auto vh : mesh.vertices()) {
    const glm::dvec3 p = to_glm(mesh.point(vh));
    if (p.x < 0.5) {
      EXPECT_EQ(p.z, 0.0);
    }
  }
  // The top of the bump is there.
  double highest = 0.0;
  for (const auto vh : mesh.vertices()) highest = std::max(highest, mesh.point(vh)[2]);
  EXPECT_NEAR(highest, 0.05, 2e-3);
}

TEST(DisplacedMesh, UvsAreKeptAndInterpolatedAtNewVertices) {
  const SurfaceMesh out = displace_mesh(flat_grid(4), make_map(64, 64, bump),
                                        {.target_edge_length = 0.01, .tolerance = 1e-3});
  ASSERT_TRUE(out.has_uvs);
  ASSERT_GT(out.mesh.n_faces(), 32u);
  // On the grid uv = (x, y) and the normal is +z, so every corner's uv is its vertex's x, y.
  for (const auto heh : out.mesh.halfedges()) {
    if (out.mesh.is_boundary(heh)) continue;
    const auto& p = out.mesh.point(out.mesh.to_vertex_handle(heh));
    const auto& t = out.mesh.texcoord2D(heh);
    ASSERT_EQ(t[0], p[0]);
    ASSERT_EQ(t[1], p[1]);
  }
  const MeshInfo info = inspect(out);
  EXPECT_EQ(info.boundary_loops, 1u);
  EXPECT_EQ(info.non_manifold_edges, 0u);
  EXPECT_EQ(info.uv_seam_edges, 0u);
}

TEST(DisplacedMesh, ClosedSphereStaysWatertight) {
  const SurfaceMesh sphere = build_surface_mesh(make_uv_sphere(8, 16));
  // Detail everywhere, and a jump across the u = 0 / u = 1 seam.
  const OIIO::ImageBuf map = make_map(64, 32, [](double u, double v) {
    return 0.03 * std::sin(6.0 * std::numbers::pi * u) * std::sin(3.0 * std::numbers::pi * v) +
           0.02 * u;
  });
  DisplaceReport report;
  const SurfaceMesh out = displace_mesh(sphere, map, {.tolerance = 2e-3}, &report);
  EXPECT_GT(out.mesh.n_faces(), 2 * sphere.mesh.n_faces());
  const MeshInfo info = inspect(out);
  EXPECT_EQ(info.boundary_edges, 0u);
  EXPECT_EQ(testing::openmesh_boundary_loops(out.mesh), 0u);
  EXPECT_EQ(info.non_manifold_edges, 0u);
  EXPECT_EQ(info.non_manifold_faces, 0u);
  EXPECT_EQ(info.components, 1u);
  EXPECT_EQ(info.euler_characteristic, 2);
  EXPECT_GT(info.uv_seam_edges, 0u);  // the seam is still a seam in uv
  EXPECT_GT(report.target_edge_length, 0.0);
}

TEST(DisplacedMesh, SeamVerticesMoveByTheMeanOfTheirUvsValues) {
  const SurfaceMesh sphere = build_surface_mesh(make_uv_sphere(6, 12));
  const int width = 32;
  // Linear in u, so bilinear lookups are exact inside and clamp to the edge texels outside.
  auto g = [width](double u) { return 0.04 * std::clamp(u, 0.5 / width, 1.0 - 0.5 / width); };
  const OIIO::ImageBuf map = make_map(width, 4, [&](double u, double) { return g(u); });
  const SurfaceMesh out = displace_mesh(sphere, map, {.tolerance = 1.0});
  ASSERT_EQ(out.mesh.n_faces(), sphere.mesh.n_faces());
  std::size_t seam_vertices = 0;
  for (const auto vh : sphere.mesh.vertices()) {
    std::vector<double> us;
    for (const auto heh : sphere.mesh.vih_range(vh)) {
      if (sphere.mesh.is_boundary(heh)) continue;
      const double u = sphere.mesh.texcoord2D(heh)[0];
      if (std::find(us.begin(), us.end(), u) == us.end()) us.push_back(u);
    }
    double expected = 0.0;
    for (const double u : us) expected += g(u) / static_cast<double>(us.size());
    if (std::find(us.begin(), us.end(), 0.0) != us.end() &&
        std::find(us.begin(), us.end(), 1.0) != us.end()) {
      ++seam_vertices;
      EXPECT_NEAR(expected, 0.02, 1e-12);
    }
    const auto& n = sphere.mesh.normal(vh);
    const glm::dvec3 moved =
        to_glm(sphere.mesh.point(vh)) + glm::dvec3(n[0], n[1], n[2]) * expected;
    const glm::dvec3 got = to_glm(out.mesh.point(vh));
    EXPECT_NEAR(glm::length(got - moved), 0.0, 1e-7) << "vertex " << vh.idx();
  }
  EXPECT_EQ(seam_vertices, 5u);  // one per latitude ring
}

TEST(DisplacedMesh, ConstantDisplacementMovesEveryVertexAlongItsNormalAndRefinesNothing) {
  const SurfaceMesh sphere = build_surface_mesh(make_uv_sphere(10, 20));
  const double d = 0.125;  // exact as the map's float
  DisplaceReport report;
  const SurfaceMesh out =
      displace_mesh(sphere, make_map(8, 8, [d](double, double) { return d; }), {}, &report);
  EXPECT_EQ(report.output_triangles, report.input_triangles);
  EXPECT_EQ(report.criterion_splits + report.conformity_splits, 0u);
  EXPECT_EQ(report.unrefined_area_fraction, 1.0);
  EXPECT_EQ(report.max_error_estimate, 0.0);
  ASSERT_EQ(out.mesh.n_vertices(), sphere.mesh.n_vertices());
  for (const auto vh : sphere.mesh.vertices()) {
    const auto& n = sphere.mesh.normal(vh);
    const glm::dvec3 expected = to_glm(sphere.mesh.point(vh)) + glm::dvec3(n[0], n[1], n[2]) * d;
    EXPECT_NEAR(glm::length(to_glm(out.mesh.point(vh)) - expected), 0.0, 1e-12);
  }
  EXPECT_EQ(inspect(out).boundary_edges, 0u);
}

TEST(DisplacedMesh, DefaultsComeFromTheTexelSizeAndTheDiagonal) {
  DisplaceReport report;
  displace_mesh(flat_grid(4), make_map(64, 64, bump), {}, &report);
  EXPECT_NEAR(report.target_edge_length, 1.0 / 64.0, 1e-12);
  EXPECT_NEAR(report.tolerance, 1e-3 * std::sqrt(2.0), 1e-15);
}

TEST(DisplacedMesh, StopsAtTheTriangleBudgetAndSaysSo) {
  DisplaceReport report;
  const SurfaceMesh out = displace_mesh(flat_grid(8), make_map(128, 128, bump),
                                        {.tolerance = 1e-5, .max_triangles = 300}, &report);
  EXPECT_TRUE(report.triangle_budget_reached);
  EXPECT_LE(out.mesh.n_faces(), 300u);
  EXPECT_GT(report.max_error_estimate, 1e-5);
  EXPECT_NE(report.reason.find("budget"), std::string::npos);
  EXPECT_EQ(inspect(out).boundary_loops, 1u);  // still conforming
}

std::string displace_error(const SurfaceMesh& mesh, const OIIO::ImageBuf& map,
                           const DisplaceOptions& options = {}) {
  try {
    displace_mesh(mesh, map, options);
  } catch (const core::Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(DisplacedMesh, BadInputIsRefusedWithTheReason) {
  const SurfaceMesh grid = flat_grid(2);
  const OIIO::ImageBuf map = make_map(8, 8, bump);
  RawMesh raw = make_uv_sphere(4, 6);
  raw.corner_uvs.clear();
  EXPECT_NE(displace_error(build_surface_mesh(raw), map).find("no uvs"), std::string::npos);
  EXPECT_NE(displace_error(grid, OIIO::ImageBuf(OIIO::ImageSpec(4, 4, 3, OIIO::TypeDesc::FLOAT)))
                .find("3 channels"),
            std::string::npos);
  EXPECT_NE(displace_error(grid, OIIO::ImageBuf()).find("empty"), std::string::npos);
  EXPECT_NE(
      displace_error(grid, make_map(4, 4, [](double, double) { return std::nan(""); })).find("NaN"),
      std::string::npos);
  EXPECT_NE(displace_error(grid, map, {.tolerance = -1.0}).find("tolerance"), std::string::npos);
  EXPECT_NE(displace_error(grid, map, {.target_edge_length = -1.0}).find("target_edge_length"),
            std::string::npos);
}

}  // namespace
}  // namespace texgen::surfaces
