// The real meshes in ../shared/data/meshes (present in CI, maybe not on a fresh clone):
// every one imports, and what is known about each holds.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "surfaces_test_support.hpp"
#include "texgen/surfaces/io/import.hpp"
#include "texgen/surfaces/mesh/info.hpp"
#include "texgen/surfaces/mesh/repair.hpp"

namespace texgen::surfaces {
namespace {

using testing::shared_meshes_dir;

#define REQUIRE_SHARED_MESHES()                                                         \
  if (!std::filesystem::is_directory(shared_meshes_dir())) {                            \
    GTEST_SKIP() << "no shared test data at " << shared_meshes_dir() << " (CI has it)"; \
  }

MeshInfo inspect_file(const std::string& name) {
  return inspect(read_raw_mesh(shared_meshes_dir() / name));
}

TEST(SharedMeshes, EveryMeshImports) {
  REQUIRE_SHARED_MESHES();
  std::size_t meshes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(shared_meshes_dir())) {
    std::string ext = entry.path().extension().string();
    if (ext == ".png") continue;
    SCOPED_TRACE(entry.path().string());
    const SurfaceMesh surface = import_mesh(entry.path());
    EXPECT_GT(surface.mesh.n_faces(), 0u);
    // Independent check of the inspector's boundary walk on the built mesh.
    EXPECT_EQ(inspect(surface).boundary_loops, testing::openmesh_boundary_loops(surface.mesh));
    ++meshes;
  }
  EXPECT_GE(meshes, 12u);
}

TEST(SharedMeshes, BunnyIsAScanWithHoles) {
  REQUIRE_SHARED_MESHES();
  const MeshInfo info = inspect_file("stanford-bunny.obj");
  EXPECT_NEAR(static_cast<double>(info.vertices), 35000.0, 1500.0);
  EXPECT_GT(info.boundary_loops, 0u);
  EXPECT_FALSE(info.has_uvs);
}

TEST(SharedMeshes, KnotHasGenusOne) {
  REQUIRE_SHARED_MESHES();
  const MeshInfo info = inspect_file("knot1.off");
  EXPECT_TRUE(info.closed());
  EXPECT_EQ(info.genus, 1);
}

TEST(SharedMeshes, BlobbyHasThreeComponents) {
  REQUIRE_SHARED_MESHES();
  EXPECT_EQ(inspect_file("blobby_3cc.off").components, 3u);
}

TEST(SharedMeshes, SpotHasUvsWithSeamsThatSurviveImport) {
  REQUIRE_SHARED_MESHES();
  const MeshInfo raw = inspect_file("spot.obj");
  ASSERT_TRUE(raw.has_uvs);
  EXPECT_GT(raw.uv_seam_edges, 0u);
  EXPECT_EQ(raw.genus, 0);
  const SurfaceMesh surface = import_mesh(shared_meshes_dir() / "spot.obj");
  EXPECT_TRUE(surface.has_uvs);
  EXPECT_EQ(inspect(surface).uv_seam_edges, raw.uv_seam_edges);
}

TEST(SharedMeshes, SpotQuadsTriangulatesToTwiceItsQuads) {
  REQUIRE_SHARED_MESHES();
  const RawMesh raw = read_raw_mesh(shared_meshes_dir() / "spot_quads.obj");
  const SurfaceMesh surface = import_mesh(shared_meshes_dir() / "spot_quads.obj");
  EXPECT_EQ(surface.mesh.n_faces(), 2 * raw.face_count());
  EXPECT_EQ(surface.build.non_manifold_faces, 0u);
  const MeshInfo info = inspect(surface);
  EXPECT_EQ(info.genus, 0);
  // The quads' diagonals are new edges inside the quads, never seams.
  EXPECT_EQ(info.uv_seam_edges, inspect(raw).uv_seam_edges);
}

TEST(SharedMeshes, MeshWithBorderIsOpen) {
  REQUIRE_SHARED_MESHES();
  const MeshInfo info = inspect_file("mesh_with_border.off");
  EXPECT_GE(info.boundary_loops, 1u);
  EXPECT_FALSE(info.closed());
}

TEST(SharedMeshes, DegenerateTrianglesAreFoundAndRepairRemovesThem) {
  REQUIRE_SHARED_MESHES();
  const auto path = shared_meshes_dir() / "degtri_sliding.off";
  ASSERT_GT(inspect_file("degtri_sliding.off").degenerate_faces, 0u);
  SurfaceMesh mesh = import_mesh(path);
  const RepairReport report = repair(mesh);
  EXPECT_GT(report.removed_degenerate_faces, 0u);
  EXPECT_EQ(inspect(mesh).degenerate_faces, 0u);
}

}  // namespace
}  // namespace texgen::surfaces
