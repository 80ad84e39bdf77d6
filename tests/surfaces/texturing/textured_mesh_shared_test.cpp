// The whole mesh pipeline on every shared mesh, as `texgen mesh` runs it: import -> repair ->
// atlas (when the mesh has no uvs) -> bake -> export as OBJ, glTF and PLY -> re-import. The
// re-imported meshes keep the face count and every corner's position and uv; the atlas has
// no flipped triangle; the glTF passes the Khronos validator with no error.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "gltf_validator_support.hpp"
#include "surfaces_test_support.hpp"
#include "texgen/core/scaled_field.hpp"
#include "texgen/core/staged_files.hpp"
#include "texgen/procedural/solid.hpp"
#include "texgen/surfaces/io/import.hpp"
#include "texgen/surfaces/mesh/info.hpp"
#include "texgen/surfaces/texturing/textured_mesh.hpp"

namespace texgen::surfaces {
namespace {

struct Corner {
  glm::dvec3 position;
  glm::dvec2 uv;
};

/// The corners of every face, in the mesh's face order.
std::vector<std::vector<Corner>> face_corners(const SurfaceMesh& mesh) {
  std::vector<std::vector<Corner>> faces;
  for (const auto fh : mesh.mesh.faces()) {
    std::vector<Corner> corners;
    for (const auto heh : mesh.mesh.fh_range(fh)) {
      const auto& p = mesh.mesh.point(mesh.mesh.to_vertex_handle(heh));
      const auto& t = mesh.mesh.texcoord2D(heh);
      corners.push_back({{p[0], p[1], p[2]}, {t[0], t[1]}});
    }
    faces.push_back(std::move(corners));
  }
  return faces;
}

/// Every face of `back` has the corners of the same face of `original` (any rotation), within
/// `position_tolerance` (object units) and `uv_tolerance`.
void expect_same_faces(const SurfaceMesh& original, const SurfaceMesh& back,
                       double position_tolerance, double uv_tolerance, const std::string& what) {
  const auto a = face_corners(original);
  const auto b = face_corners(back);
  ASSERT_EQ(a.size(), b.size()) << what << ": face count";
  ASSERT_TRUE(back.has_uvs) << what;
  for (std::size_t f = 0; f < a.size(); ++f) {
    ASSERT_EQ(a[f].size(), b[f].size()) << what << " face " << f;
    for (const Corner& corner : a[f]) {
      const auto match = std::find_if(b[f].begin(), b[f].end(), [&](const Corner& c) {
        return glm::length(c.position - corner.position) <= position_tolerance;
      });
      ASSERT_NE(match, b[f].end()) << what << " face " << f << ": corner position not found";
      ASSERT_LE(glm::length(match->uv - corner.uv), uv_tolerance) << what << " face " << f;
    }
  }
}

class SharedMeshPipeline : public ::testing::TestWithParam<const char*> {};

TEST_P(SharedMeshPipeline, ExportsRoundTripAndGltfValidates) {
  if (!std::filesystem::is_directory(testing::shared_meshes_dir())) {
    GTEST_SKIP() << "no shared test data at " << testing::shared_meshes_dir() << " (CI has it)";
  }
  ASSERT_TRUE(testing::gltf_validator::validator_installed());
  const std::filesystem::path file = testing::shared_meshes_dir() / GetParam();
  const std::string stem = file.stem().string();
  SurfaceMesh input = import_mesh(file);
  const ObjectFrame frame = unit_object_frame(input);
  const core::ScaledField marble(procedural::make_solid("marble", {}, {}), frame.origin,
                                 frame.scale);
  TexturedMeshOptions options;
  options.bake.size = 256;
  options.bake.name = stem;
  const TexturedMesh textured =
      texture_mesh(std::move(input), marble, options, 2, core::Progress::silent());
  if (textured.atlas) {
    EXPECT_EQ(textured.atlas->flipped_triangles, 0u);
  }
  const MeshInfo info = inspect(textured.mesh);
  const double diagonal = info.bbox_diagonal();

  testing::ScratchDir dir;
  for (const MeshFormat format : {MeshFormat::obj, MeshFormat::gltf, MeshFormat::ply}) {
    const std::string extension = mesh_format_extension(format);
    const std::filesystem::path folder = dir / extension.substr(1);
    std::filesystem::create_directories(folder);
    core::StagedFiles staged(folder);
    stage_textured_mesh(textured, format, stem, staged);
    staged.commit();
    const SurfaceMesh back = import_mesh(folder / (stem + extension));
    // OBJ holds the shortest exact decimals; glTF and PLY hold floats.
    const bool exact = format == MeshFormat::obj;
    expect_same_faces(textured.mesh, back, exact ? 0.0 : 1e-6 * diagonal, exact ? 0.0 : 1e-6,
                      stem + extension);
  }
  const std::filesystem::path gltf = dir / "gltf" / (stem + ".gltf");
  const auto result = testing::gltf_validator::run(
      "node " +
      testing::gltf_validator::quoted(testing::gltf_validator::kValidatorDir / "validate.js") +
      " " + testing::gltf_validator::quoted(gltf));
  const auto counts = testing::gltf_validator::counts_for(result.output, gltf);
  EXPECT_EQ(counts.errors, 0) << result.output;
  EXPECT_EQ(counts.warnings, 0) << result.output;
}

INSTANTIATE_TEST_SUITE_P(EveryMesh, SharedMeshPipeline,
                         ::testing::ValuesIn(testing::kSharedMeshFiles), testing::file_param_name);

}  // namespace
}  // namespace texgen::surfaces
