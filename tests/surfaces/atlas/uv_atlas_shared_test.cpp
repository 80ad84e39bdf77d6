// build_atlas() on the real meshes in ../shared/data/meshes (present in CI): every mesh gets a
// valid atlas; bunny, cow and spot meet the stretch and packing targets of issues 3 and 13;
// every mesh, repaired as `texgen bench mesh` does, the packing target of issue 13.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "surfaces_test_support.hpp"
#include "texgen/surfaces/atlas/uv_atlas.hpp"
#include "texgen/surfaces/io/import.hpp"
#include "texgen/surfaces/mesh/repair.hpp"
#include "uv_atlas_checks.hpp"

namespace texgen::surfaces {
namespace {

using testing::shared_meshes_dir;

#define REQUIRE_SHARED_MESHES()                                                         \
  if (!std::filesystem::is_directory(shared_meshes_dir())) {                            \
    GTEST_SKIP() << "no shared test data at " << shared_meshes_dir() << " (CI has it)"; \
  }

// Targets for bunny, cow and spot (default options, 2048^2 map): issue 3's stretch, issue 13's
// packing (issue 3 asked for 0.6).
constexpr double kStretchTarget = 1.15;
constexpr double kPackingTarget = 0.7;

struct Atlased {
  SurfaceMesh mesh;
  AtlasReport report;
};

Atlased atlas_file(const std::filesystem::path& path, const AtlasOptions& options = {}) {
  Atlased out{import_mesh(path), {}};
  out.mesh.has_uvs = false;  // re-atlas meshes that come with uvs (spot)
  out.report = build_atlas(out.mesh, options, core::Progress::silent());
  std::cout << path.filename().string() << ": " << out.report.triangles << " triangles, "
            << out.report.charts << " charts, " << out.report.flipped_triangles
            << " flipped, stretch " << out.report.l2_stretch << ", packing "
            << out.report.packing_efficiency << ", seam length " << out.report.seam_length << ", "
            << out.report.merges << " merges, " << out.report.texels_per_unit << " texels/unit, "
            << out.report.splits << " splits, " << out.report.seconds << " s\n";
  ::testing::Test::RecordProperty("charts", std::to_string(out.report.charts));
  ::testing::Test::RecordProperty("stretch", std::to_string(out.report.l2_stretch));
  ::testing::Test::RecordProperty("packing", std::to_string(out.report.packing_efficiency));
  ::testing::Test::RecordProperty("seam_length", std::to_string(out.report.seam_length));
  ::testing::Test::RecordProperty("seconds", std::to_string(out.report.seconds));
  return out;
}

void expect_valid(const Atlased& a, const AtlasOptions& options = {}) {
  const testing::AtlasCheck check =
      testing::check_atlas(a.mesh, options.map_size, options.padding_texels);
  EXPECT_EQ(a.report.flipped_triangles, 0u);
  EXPECT_EQ(check.flipped, 0u);
  EXPECT_EQ(check.bad_uvs, 0u);
  EXPECT_EQ(check.shared_texels, 0u);
  EXPECT_EQ(check.padding_breaches, 0u);
  EXPECT_EQ(check.charts, a.report.charts);
}

// A test name from a mesh file name: its stem, '-' as '_'.
std::string file_test_name(const ::testing::TestParamInfo<const char*>& info) {
  std::string name = info.param;
  name = name.substr(0, name.find('.'));
  for (char& c : name) {
    if (c == '-') c = '_';
  }
  return name;
}

class TargetMesh : public ::testing::TestWithParam<const char*> {};

TEST_P(TargetMesh, MeetsStretchAndPackingTargets) {
  REQUIRE_SHARED_MESHES();
  const Atlased a = atlas_file(shared_meshes_dir() / GetParam());
  expect_valid(a);
  EXPECT_LE(a.report.l2_stretch, kStretchTarget);
  EXPECT_GE(a.report.packing_efficiency, kPackingTarget);
}

INSTANTIATE_TEST_SUITE_P(Issue3, TargetMesh,
                         ::testing::Values("stanford-bunny.obj", "cow.obj", "spot.obj"),
                         [](const auto& test_info) {
                           std::string name = test_info.param;
                           return name.substr(0, name.find_first_of("-."));
                         });

// The other meshes: a valid atlas (on a 1024^2 map with 2 texels of padding, the setting of
// issue 13, to keep the check fast).
const char* const kOtherMeshes[] = {
    "blobby_3cc.off", "degtri_sliding.off", "elephant-with-holes.off",
    "fandisk.off",    "knot1.off",          "mesh_with_border.off",
    "sphere.off",     "spot_quads.obj",     "suzanne.obj"};

class OtherMesh : public ::testing::TestWithParam<const char*> {};

TEST_P(OtherMesh, GetsAValidAtlas) {
  REQUIRE_SHARED_MESHES();
  AtlasOptions options;
  options.map_size = 1024;
  options.padding_texels = 2;
  expect_valid(atlas_file(shared_meshes_dir() / GetParam(), options), options);
}

INSTANTIATE_TEST_SUITE_P(Shared, OtherMesh, ::testing::ValuesIn(kOtherMeshes), file_test_name);

TEST(UvAtlasShared, EveryMeshInTheFolderIsCovered) {
  REQUIRE_SHARED_MESHES();
  std::set<std::string> covered(std::begin(kOtherMeshes), std::end(kOtherMeshes));
  covered.insert({"stanford-bunny.obj", "cow.obj", "spot.obj"});
  for (const auto& entry : std::filesystem::directory_iterator(shared_meshes_dir())) {
    if (entry.path().extension() == ".png") continue;
    EXPECT_TRUE(covered.count(entry.path().filename().string()))
        << entry.path() << " has no atlas test: add it to kOtherMeshes";
  }
}

// Issue 13: the median seam length (seam edges' 3D length / sqrt(area)) over the shared meshes
// at 1024^2 with 2 texels of padding stays <= 18 (xatlas's best variant: 18.6; 14.4 before
// charts were merged, 10.2 after).
TEST(UvAtlasShared, MedianSeamLengthIsAtMost18) {
  REQUIRE_SHARED_MESHES();
  AtlasOptions options;
  options.map_size = 1024;
  options.padding_texels = 2;
  std::vector<double> seams;
  for (const auto& entry : std::filesystem::directory_iterator(shared_meshes_dir())) {
    if (entry.path().extension() == ".png") continue;
    SurfaceMesh mesh = import_mesh(entry.path());
    mesh.has_uvs = false;
    seams.push_back(build_atlas(mesh, options, core::Progress::silent()).seam_length);
  }
  ASSERT_FALSE(seams.empty());
  std::sort(seams.begin(), seams.end());
  const std::size_t n = seams.size();
  const double median = n % 2 == 1 ? seams[n / 2] : 0.5 * (seams[n / 2 - 1] + seams[n / 2]);
  std::cout << "median seam length over " << n << " meshes: " << median << "\n";
  EXPECT_LE(median, 18.0);
}

// Issue 13: packing >= 0.7 at 1024^2 with 2 texels of padding on every shared mesh, repaired
// first as `texgen bench mesh` does.

class SharedMeshPacking : public ::testing::TestWithParam<const char*> {};

TEST_P(SharedMeshPacking, ReachesTheIssue13Target) {
  REQUIRE_SHARED_MESHES();
  AtlasOptions options;
  options.map_size = 1024;
  options.padding_texels = 2;
  Atlased a{import_mesh(shared_meshes_dir() / GetParam()), {}};
  repair(a.mesh);
  a.mesh.has_uvs = false;
  a.report = build_atlas(a.mesh, options, core::Progress::silent());
  std::cout << GetParam() << " (repaired): " << a.report.charts << " charts, packing "
            << a.report.packing_efficiency << ", stretch " << a.report.l2_stretch
            << ", seam length " << a.report.seam_length << "\n";
  expect_valid(a, options);
  EXPECT_LE(a.report.l2_stretch, kStretchTarget);
  EXPECT_GE(a.report.packing_efficiency, kPackingTarget);
}

INSTANTIATE_TEST_SUITE_P(Issue13, SharedMeshPacking,
                         ::testing::Values("blobby_3cc.off", "cow.obj", "degtri_sliding.off",
                                           "elephant-with-holes.off", "fandisk.off", "knot1.off",
                                           "mesh_with_border.off", "sphere.off", "spot.obj",
                                           "spot_quads.obj", "stanford-bunny.obj", "suzanne.obj"),
                         file_test_name);

TEST(UvAtlasShared, MeasuresSpotsOwnUvs) {
  REQUIRE_SHARED_MESHES();
  const SurfaceMesh spot = import_mesh(shared_meshes_dir() / "spot.obj");
  const AtlasReport report = measure_atlas(spot, 1024);
  std::cout << "spot.obj own uvs: " << report.charts << " charts, " << report.flipped_triangles
            << " flipped, stretch " << report.l2_stretch << ", packing "
            << report.packing_efficiency << "\n";
  EXPECT_GE(report.charts, 1u);
  EXPECT_GT(report.packing_efficiency, 0.0);
  EXPECT_GE(report.l2_stretch, 1.0);
}

}  // namespace
}  // namespace texgen::surfaces
