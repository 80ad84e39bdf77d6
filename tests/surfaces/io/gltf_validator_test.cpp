// The Khronos glTF-Validator (npm package gltf-validator, installed by scripts/setup.sh into
// tests/tools/gltf-validator) finds no error and no warning in our glTF exports, with their
// .bin and texture PNGs loaded. Missing node or validator is a failure, never a skip.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include <OpenImageIO/imagebufalgo.h>

#include "gltf_validator_support.hpp"
#include "surfaces_test_support.hpp"
#include "texgen/core/texture_set.hpp"
#include "texgen/surfaces/displacement/displaced_mesh.hpp"
#include "texgen/surfaces/io/export.hpp"
#include "texgen/surfaces/mesh/generators.hpp"

namespace texgen::surfaces {
namespace {

using testing::ScratchDir;
using namespace testing::gltf_validator;

TEST(GltfValidator, ExportedMeshesHaveNoErrorsOrWarnings) {
  ASSERT_TRUE(validator_installed());
  ScratchDir dir;
  const core::TextureSet set = testing::flat_texture_set("maps", 16);
  core::write_texture_set(set, dir.path());
  const MaterialFiles material = material_for_texture_set(set.name, set.height_amplitude);

  std::vector<std::filesystem::path> files;
  auto add = [&](const std::string& stem, const SurfaceMesh& mesh, const MaterialFiles& m) {
    write_gltf(mesh, m, dir / (stem + ".gltf"));
    files.push_back(dir / (stem + ".gltf"));
  };
  add("sphere", build_surface_mesh(make_uv_sphere(12, 24)), material);
  add("torus", build_surface_mesh(make_torus(24, 12)), material);
  add("cube", build_surface_mesh(make_cube()), material);
  RawMesh plain = make_uv_sphere(6, 8);
  plain.corner_uvs.clear();
  add("no_uvs", build_surface_mesh(plain), MaterialFiles{});
  // A refined, displaced mesh too (new vertices, interpolated uvs and normals).
  OIIO::ImageBuf bumps(OIIO::ImageSpec(32, 32, 1, OIIO::TypeDesc::FLOAT));
  OIIO::ImageBufAlgo::noise(bumps, "uniform", 0.0f, 0.05f, true, 7);
  add("displaced", displace_mesh(build_surface_mesh(make_uv_sphere(8, 16)), bumps), material);

  std::string command = "node " + quoted(kValidatorDir / "validate.js");
  for (const auto& file : files) command += " " + quoted(file);
  const CommandResult result = run(command);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  for (const auto& file : files) {
    SCOPED_TRACE(file.filename().string());
    const Counts counts = counts_for(result.output, file);
    EXPECT_EQ(counts.errors, 0) << result.output;
    EXPECT_EQ(counts.warnings, 0) << result.output;
  }
}

TEST(GltfValidator, ReportsErrorsInABrokenFile) {
  ASSERT_TRUE(validator_installed());
  ScratchDir dir;
  write_gltf(build_surface_mesh(make_cube()), MaterialFiles{}, dir / "cube.gltf");
  std::filesystem::resize_file(dir / "cube.bin", 16);  // truncate the buffer
  const CommandResult result =
      run("node " + quoted(kValidatorDir / "validate.js") + " " + quoted(dir / "cube.gltf"));
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_GT(counts_for(result.output, dir / "cube.gltf").errors, 0) << result.output;
}

}  // namespace
}  // namespace texgen::surfaces
