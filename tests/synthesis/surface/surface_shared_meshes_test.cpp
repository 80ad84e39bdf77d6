// Synthesis over every shared mesh (../shared/data/meshes; skipped without it): it runs,
// every coordinate lies inside the exemplar, and the surface is covered by continuous
// exemplar patches (random coordinates give about 0 coherent edges).

#include <gtest/gtest.h>

#include <filesystem>

#include <tbb/task_arena.h>

#include "../../surfaces/surfaces_test_support.hpp"
#include "synthesis_test_images.hpp"
#include "texgen/surfaces/io/import.hpp"
#include "texgen/surfaces/mesh/repair.hpp"
#include "texgen/synthesis/surface/synthesize_surface.hpp"

namespace texgen::synthesis {
namespace {

class SurfaceSynthesisSharedMeshes : public ::testing::TestWithParam<const char*> {};

TEST_P(SurfaceSynthesisSharedMeshes, CoversTheSurfaceWithCoherentPatches) {
  const std::filesystem::path file = surfaces::testing::shared_meshes_dir() / GetParam();
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no shared mesh " << file << " (CI has it)";
  surfaces::SurfaceMesh mesh = surfaces::import_mesh(file);
  surfaces::repair(mesh);
  const Exemplar exemplar = testing::blob_exemplar(64, 64);
  SurfaceOptions options;  // the default texel size: 4k-41k synthesis vertices
  options.iterations = 4;
  SurfaceSynthesis result;
  tbb::task_arena arena(2);
  arena.execute(
      [&] { result = synthesize_surface(exemplar, mesh.mesh, options, core::Progress::silent()); });
  ASSERT_EQ(result.coord.size(), result.mesh.n_vertices());
  for (const glm::vec2 c : result.coord) {
    ASSERT_TRUE(c.x >= 0.0f && c.y >= 0.0f && c.x <= 63.0f && c.y <= 63.0f) << c.x << "," << c.y;
  }
  ::testing::Test::RecordProperty("coherent_edges", std::to_string(result.report.coherent_edges));
  ::testing::Test::RecordProperty("vertices", std::to_string(result.coord.size()));
  EXPECT_GT(result.report.coherent_edges, 0.3);
  EXPECT_LT(result.report.levels.front().mean_match_error, 0.02);
}

INSTANTIATE_TEST_SUITE_P(SharedMeshes, SurfaceSynthesisSharedMeshes,
                         ::testing::ValuesIn(surfaces::testing::kSharedMeshFiles),
                         surfaces::testing::file_param_name);

}  // namespace
}  // namespace texgen::synthesis
