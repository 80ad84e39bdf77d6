// build_atlas() on generated meshes and measure_atlas() on hand-made layouts.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include <tbb/global_control.h>

#include "texgen/core/error.hpp"
#include "texgen/surfaces/atlas/uv_atlas.hpp"
#include "texgen/surfaces/mesh/generators.hpp"
#include "uv_atlas_checks.hpp"

namespace texgen::surfaces {
namespace {

using testing::AtlasCheck;
using testing::check_atlas;

constexpr int kMapSize = 512;

AtlasOptions small_map() {
  AtlasOptions options;
  options.map_size = kMapSize;
  return options;
}

SurfaceMesh without_uvs(const RawMesh& raw) {
  SurfaceMesh surface = build_surface_mesh(raw);
  surface.has_uvs = false;
  return surface;
}

// A flat n x n grid of unit quads in the z = 0 plane, no uvs.
RawMesh flat_grid(std::uint32_t n) {
  RawMesh raw;
  for (std::uint32_t y = 0; y <= n; ++y) {
    for (std::uint32_t x = 0; x <= n; ++x) raw.add_vertex({x, y, 0.0});
  }
  for (std::uint32_t y = 0; y < n; ++y) {
    for (std::uint32_t x = 0; x < n; ++x) {
      const std::uint32_t a = y * (n + 1) + x;
      raw.add_face({a, a + 1, a + n + 2, a + n + 1});
    }
  }
  return raw;
}

std::vector<double> all_uvs(const SurfaceMesh& surface) {
  std::vector<double> uvs;
  for (const auto h : surface.mesh.halfedges()) {
    const auto& t = surface.mesh.texcoord2D(h);
    uvs.push_back(t[0]);
    uvs.push_back(t[1]);
  }
  return uvs;
}

struct GeneratedCase {
  const char* name;
  RawMesh (*make)();
};

class GeneratedMeshAtlas : public ::testing::TestWithParam<GeneratedCase> {};

TEST_P(GeneratedMeshAtlas, IsValidUnflippedAndPaddedWithoutOverlap) {
  SurfaceMesh surface = without_uvs(GetParam().make());
  const AtlasOptions options = small_map();
  const AtlasReport report = build_atlas(surface, options, core::Progress::silent());
  ASSERT_TRUE(surface.has_uvs);
  const AtlasCheck check = check_atlas(surface, options.map_size, options.padding_texels);
  EXPECT_EQ(check.bad_uvs, 0u);
  EXPECT_EQ(check.flipped, 0u);
  EXPECT_EQ(check.shared_texels, 0u);
  EXPECT_EQ(check.padding_breaches, 0u);
  EXPECT_EQ(report.flipped_triangles, 0u);
  EXPECT_EQ(report.charts, check.charts);
  EXPECT_EQ(report.triangles, surface.mesh.n_faces());
  EXPECT_EQ(report.map_size, options.map_size);
  EXPECT_GE(report.l2_stretch, 1.0 - 1e-12);
  EXPECT_LE(report.l2_stretch, options.max_stretch);
  EXPECT_GT(report.packing_efficiency, 0.0);
  EXPECT_LE(report.packing_efficiency, 1.0);
  EXPECT_GT(report.texels_per_unit, 0.0);
  EXPECT_GE(report.seconds, 0.0);
  // The report is what measure_atlas() finds on the written uvs.
  const AtlasReport measured = measure_atlas(surface, options.map_size);
  EXPECT_EQ(measured.charts, report.charts);
  EXPECT_DOUBLE_EQ(measured.l2_stretch, report.l2_stretch);
  EXPECT_DOUBLE_EQ(measured.packing_efficiency, report.packing_efficiency);
  std::cout << GetParam().name << ": charts " << report.charts << ", stretch " << report.l2_stretch
            << ", packing " << report.packing_efficiency << ", splits " << report.splits << "\n";
}

INSTANTIATE_TEST_SUITE_P(
    Generated, GeneratedMeshAtlas,
    ::testing::Values(GeneratedCase{"sphere", [] { return make_uv_sphere(); }},
                      GeneratedCase{"torus", [] { return make_torus(); }},
                      GeneratedCase{"cube", [] { return make_cube(); }},
                      GeneratedCase{"sphere_with_hole", [] { return make_sphere_with_hole(); }},
                      GeneratedCase{"nonmanifold_fan", [] { return make_nonmanifold_fan(5); }},
                      GeneratedCase{"degenerate_strip", [] { return make_degenerate_strip(); }},
                      GeneratedCase{"soup", [] { return make_soup(make_uv_sphere(8, 12)); }}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

TEST(UvAtlas, FlatGridIsOneSeamlessIsometricChart) {
  SurfaceMesh surface = without_uvs(flat_grid(6));
  const AtlasReport report = build_atlas(surface, small_map(), core::Progress::silent());
  EXPECT_EQ(report.charts, 1u);
  EXPECT_NEAR(report.l2_stretch, 1.0, 1e-9);
  // No seams: all corners of a vertex share one uv.
  const TriMesh& mesh = surface.mesh;
  for (const auto v : mesh.vertices()) {
    std::vector<TriMesh::TexCoord2D> corners;
    for (const auto h : mesh.vih_range(v)) {
      if (!mesh.is_boundary(h)) corners.push_back(mesh.texcoord2D(h));
    }
    for (const auto& uv : corners) EXPECT_EQ(uv, corners.front()) << "vertex " << v.idx();
  }
}

TEST(UvAtlas, PlanarQuadHasStretchOne) {
  RawMesh quad;
  for (const auto& p :
       {glm::dvec3(0, 0, 0), glm::dvec3(3, 0, 1), glm::dvec3(3, 2, 1), glm::dvec3(0, 2, 0)}) {
    quad.add_vertex(p);
  }
  quad.add_face({0, 1, 2, 3});
  SurfaceMesh surface = without_uvs(quad);
  const AtlasReport report = build_atlas(surface, small_map(), core::Progress::silent());
  EXPECT_EQ(report.charts, 1u);
  EXPECT_EQ(report.flipped_triangles, 0u);
  EXPECT_NEAR(report.l2_stretch, 1.0, 1e-9);
}

TEST(UvAtlas, ClosedSphereNeedsSeveralChartsAndKeepsStretchLow) {
  SurfaceMesh surface = without_uvs(make_uv_sphere(24, 48));
  const AtlasReport report = build_atlas(surface, small_map(), core::Progress::silent());
  EXPECT_GT(report.charts, 1u);
  EXPECT_LE(report.l2_stretch, 1.15);
}

// Grown with a tight normal limit (10 degrees), the sphere's charts are small and far below
// the stretch limit; merging joins neighbours while the merged chart stays valid.
TEST(UvAtlas, SmallChartsAreMergedWithinTheStretchLimitWithoutOverlap) {
  SurfaceMesh surface = without_uvs(make_uv_sphere(24, 48));
  AtlasOptions options = small_map();
  options.max_normal_deviation_deg = 10.0;
  const AtlasReport report = build_atlas(surface, options, core::Progress::silent());
  std::cout << report.charts << " charts, " << report.merges << " merges, seam length "
            << report.seam_length << ", stretch " << report.l2_stretch << "\n";
  EXPECT_GT(report.merges, 0u);
  EXPECT_EQ(report.flipped_triangles, 0u);
  EXPECT_LE(report.l2_stretch, small_map().max_stretch);
  const AtlasCheck check = check_atlas(surface, kMapSize, small_map().padding_texels);
  EXPECT_EQ(check.shared_texels, 0u);
  EXPECT_EQ(check.padding_breaches, 0u);
}

TEST(UvAtlas, FixedDensityIsHonoured) {
  // A lone planar quad is laid out isometrically, so uv lengths are 3D lengths x density.
  SurfaceMesh surface = without_uvs(flat_grid(1));
  AtlasOptions options = small_map();
  options.texels_per_unit = 100.0;
  const AtlasReport report = build_atlas(surface, options, core::Progress::silent());
  EXPECT_DOUBLE_EQ(report.texels_per_unit, 100.0);
  const TriMesh& mesh = surface.mesh;
  for (const auto h : mesh.halfedges()) {
    if (mesh.is_boundary(h)) continue;
    const auto a = mesh.texcoord2D(h);
    const auto b = mesh.texcoord2D(mesh.prev_halfedge_handle(h));
    const double uv_texels = (a - b).norm() * options.map_size;
    const double length = mesh.calc_edge_length(h);
    EXPECT_NEAR(uv_texels, 100.0 * length, 1e-9);
  }
}

TEST(UvAtlas, DensityTooHighForTheMapThrows) {
  SurfaceMesh surface = without_uvs(make_uv_sphere());
  AtlasOptions options = small_map();
  options.texels_per_unit = 1e4;
  EXPECT_THROW(build_atlas(surface, options, core::Progress::silent()), core::Error);
}

TEST(UvAtlas, ZeroAreaTriangleGetsAValidUv) {
  SurfaceMesh surface = without_uvs(make_degenerate_strip());
  build_atlas(surface, small_map(), core::Progress::silent());
  for (const auto f : surface.mesh.faces()) {
    std::vector<TriMesh::TexCoord2D> uv;
    for (const auto h : surface.mesh.fh_range(f)) uv.push_back(surface.mesh.texcoord2D(h));
    const auto e1 = uv[1] - uv[0];
    const auto e2 = uv[2] - uv[0];
    EXPECT_GT(e1[0] * e2[1] - e1[1] * e2[0], 0.0) << "face " << f.idx();
  }
}

TEST(UvAtlas, SameMeshGivesIdenticalUvsWhateverTheThreads) {
  SurfaceMesh a = without_uvs(make_torus());
  SurfaceMesh b = without_uvs(make_torus());
  build_atlas(a, small_map(), core::Progress::silent());
  {
    tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    build_atlas(b, small_map(), core::Progress::silent());
  }
  const std::vector<double> ua = all_uvs(a);
  const std::vector<double> ub = all_uvs(b);
  ASSERT_EQ(ua.size(), ub.size());
  EXPECT_EQ(std::memcmp(ua.data(), ub.data(), ua.size() * sizeof(double)), 0);
}

TEST(UvAtlas, RefusesEmptyMeshesAndBadOptions) {
  SurfaceMesh empty;
  EXPECT_THROW(build_atlas(empty, small_map(), core::Progress::silent()), core::Error);
  SurfaceMesh sphere = without_uvs(make_uv_sphere(4, 6));
  auto with = [&](auto change) {
    AtlasOptions options = small_map();
    change(options);
    return options;
  };
  const std::vector<AtlasOptions> bad = {
      with([](AtlasOptions& o) { o.map_size = 0; }),
      with([](AtlasOptions& o) { o.texels_per_unit = -1.0; }),
      with([](AtlasOptions& o) { o.padding_texels = -1; }),
      with([](AtlasOptions& o) { o.max_normal_deviation_deg = 90.0; }),
      with([](AtlasOptions& o) { o.max_stretch = 0.5; })};
  for (const AtlasOptions& options : bad) {
    EXPECT_THROW(build_atlas(sphere, options, core::Progress::silent()), core::Error);
  }
  EXPECT_THROW(measure_atlas(sphere, kMapSize), core::Error);  // no uvs
}

TEST(UvAtlas, TooManyChartsForThePaddingThrows) {
  // 50 separate triangles need 50 (1 + 2 * 16)^2-ish texel cells: more than a 64^2 map has.
  RawMesh soup = make_soup(make_uv_sphere(6, 5));
  SurfaceMesh surface = without_uvs(soup);
  AtlasOptions options;
  options.map_size = 64;
  options.padding_texels = 16;
  EXPECT_THROW(build_atlas(surface, options, core::Progress::silent()), core::Error);
}

// measure_atlas() on hand-made layouts of the unit square (two triangles).
SurfaceMesh unit_square_with_uvs(const std::array<glm::dvec2, 4>& uv) {
  RawMesh raw;
  for (const auto& p :
       {glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(1, 1, 0), glm::dvec3(0, 1, 0)}) {
    raw.add_vertex(p);
  }
  const std::array<std::uint32_t, 3> t0{0, 1, 2}, t1{0, 2, 3};
  const std::array<glm::dvec2, 3> uv0{uv[0], uv[1], uv[2]}, uv1{uv[0], uv[2], uv[3]};
  raw.add_face(t0, uv0);
  raw.add_face(t1, uv1);
  return build_surface_mesh(raw);
}

TEST(MeasureAtlas, IdentityLayoutIsIsometricAndFillsTheSquare) {
  const SurfaceMesh square = unit_square_with_uvs({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}});
  const AtlasReport report = measure_atlas(square, 256);
  EXPECT_EQ(report.charts, 1u);
  EXPECT_EQ(report.flipped_triangles, 0u);
  EXPECT_NEAR(report.l2_stretch, 1.0, 1e-12);
  EXPECT_NEAR(report.packing_efficiency, 1.0, 1e-12);
  EXPECT_NEAR(report.texels_per_unit, 256.0, 1e-9);
  EXPECT_EQ(report.seam_length, 0.0);  // one chart: its border is the mesh's, not a seam
}

TEST(MeasureAtlas, AnisotropicLayoutHasTheAnalyticStretch) {
  // u squeezed to half; once uvs are scaled to the 3D area the singular values of the
  // uv -> 3D Jacobian are sqrt(2) and 1/sqrt(2), so L2 = sqrt((2 + 1/2) / 2) = sqrt(1.25).
  const SurfaceMesh square = unit_square_with_uvs({{{0, 0}, {0.5, 0}, {0.5, 1}, {0, 1}}});
  const AtlasReport report = measure_atlas(square, 256);
  EXPECT_NEAR(report.l2_stretch, std::sqrt(1.25), 1e-12);
  EXPECT_NEAR(report.packing_efficiency, 0.5, 1e-12);
}

TEST(MeasureAtlas, CountsAFoldedTriangleAsFlipped) {
  // The second triangle's uv corner (0,1) folded over the diagonal to (0.9,0.5): its uv area
  // is negative while the chart's total stays positive.
  const SurfaceMesh square = unit_square_with_uvs({{{0, 0}, {1, 0}, {1, 1}, {0.9, 0.5}}});
  const AtlasReport report = measure_atlas(square, 256);
  EXPECT_EQ(report.charts, 1u);
  EXPECT_EQ(report.flipped_triangles, 1u);
}

TEST(MeasureAtlas, SeparatesChartsAtUvSeams) {
  const SurfaceMesh cube = build_surface_mesh(make_cube());
  const AtlasReport report = measure_atlas(cube, 256);
  EXPECT_EQ(report.charts, 6u);  // every cube face maps the whole uv square on its own
  EXPECT_EQ(report.flipped_triangles, 0u);
  // All 12 edges (side s) are seams, the face diagonals are not: 12 s / sqrt(6 s^2).
  EXPECT_NEAR(report.seam_length, 12.0 / std::sqrt(6.0), 1e-9);
}

}  // namespace
}  // namespace texgen::surfaces
