// `texgen mesh [FILE] --texture solid:NAME ... -o DIR`: a textured mesh and its texture set
// land together; bad input gives one line naming the file or option, a non-zero exit and
// nothing written.

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test_support.hpp"

namespace texgen::cli {
namespace {

using testing::Sandbox;

/// A closed octahedron as OFF (no uvs, so the atlas is built).
const char* kOctahedron =
    "OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
    "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n";

/// Runs `texgen -q mesh octa.off --texture solid:marble OPTIONS -o out` on the octahedron in
/// `sandbox`; returns the output folder.
std::filesystem::path texture_octahedron(const Sandbox& sandbox, const std::string& options) {
  sandbox.write_file("octa.off", kOctahedron);
  const testing::RunResult result =
      sandbox.run("-q mesh octa.off --texture solid:marble " + options + " -o out");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  return sandbox.work() / "out";
}

TEST(CliMeshTexture, ObjOutputHasMeshMaterialAndEveryMap) {
  Sandbox sandbox;
  const std::filesystem::path out = texture_octahedron(sandbox, "--size 64");
  for (const char* file : {"octa.obj", "octa.mtl", "octa.json"}) {
    EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
  }
  for (const std::string& suffix : testing::map_suffixes()) {
    EXPECT_TRUE(std::filesystem::exists(out / ("octa" + suffix))) << suffix;
  }
  // By default the MTL is Blender's flavour: the normal map on map_Bump.
  const std::string mtl = testing::read_text(out / "octa.mtl");
  EXPECT_NE(mtl.find("\nmap_Kd octa_basecolor.png\n"), std::string::npos) << mtl;
  EXPECT_NE(mtl.find("\nmap_Bump -bm 1 octa_normal.png\n"), std::string::npos) << mtl;
  EXPECT_EQ(mtl.find("octa_height.png"), std::string::npos) << mtl;
  const nlohmann::json manifest = testing::read_json(out / "octa.json");
  EXPECT_EQ(manifest.at("mesh_file"), "octa.obj");
  EXPECT_EQ(manifest.at("mtl_flavour"), "blender");
  EXPECT_EQ(manifest.at("generator"), "solid:marble");
  EXPECT_EQ(manifest.at("atlas").at("flipped_triangles"), 0);
  EXPECT_TRUE(manifest.contains("object_frame"));
  EXPECT_EQ(testing::decode(out / "octa_basecolor.png").spec.width, 64);
}

TEST(CliMeshTexture, MtlSpecNamesHeightNormalAndDisplacementOnTheSpecKeys) {
  Sandbox sandbox;
  const std::filesystem::path out = texture_octahedron(sandbox, "--size 32 --mtl spec");
  const std::string mtl = testing::read_text(out / "octa.mtl");
  EXPECT_NE(mtl.find("\nmap_Kd octa_basecolor.png\n"), std::string::npos) << mtl;
  EXPECT_NE(mtl.find("\nmap_Bump -bm "), std::string::npos) << mtl;
  EXPECT_NE(mtl.find(" octa_height.png\n"), std::string::npos) << mtl;
  EXPECT_NE(mtl.find("\nnorm octa_normal.png\n"), std::string::npos) << mtl;
  EXPECT_NE(mtl.find("\ndisp octa_displacement.exr\n"), std::string::npos) << mtl;
  EXPECT_EQ(testing::read_json(out / "octa.json").at("mtl_flavour"), "spec");
}

TEST(CliMeshTexture, DefaultMeshWithGltfAndPly) {
  for (const char* format : {"gltf", "ply"}) {
    Sandbox sandbox;
    const testing::RunResult result = sandbox.run(
        std::string("-q mesh --texture solid:granite --size 32 --format ") + format + " -o out");
    ASSERT_EQ(result.exit_code, 0) << format << ": " << result.err;
    bool found = false;
    for (const auto& entry : std::filesystem::directory_iterator(sandbox.work() / "out")) {
      found |= entry.path().extension() == std::string(".") + format;
    }
    EXPECT_TRUE(found) << format;
    // Only an OBJ has an MTL flavour.
    const nlohmann::json manifest = testing::read_json(sandbox.work() / "out" / "torus.json");
    EXPECT_EQ(manifest.at("mesh_file"), std::string("torus.") + format);
    EXPECT_FALSE(manifest.contains("mtl_flavour")) << format;
  }
}

TEST(CliMeshTexture, DisplaceReportsTheTriangleCountChosen) {
  Sandbox sandbox;
  sandbox.write_file("octa.off", kOctahedron);
  const testing::RunResult result =
      sandbox.run("mesh octa.off --texture solid:cells --size 64 --displace -o out");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("triangles"), std::string::npos) << result.out;
  const nlohmann::json manifest = testing::read_json(sandbox.work() / "out" / "octa.json");
  EXPECT_GE(manifest.at("displacement").at("output_triangles").get<int>(), 8);
}

TEST(CliMeshTexture, BadInputGivesOneLineAndWritesNothing) {
  Sandbox sandbox;
  sandbox.write_file("octa.off", kOctahedron);
  sandbox.write_file("broken.off", "OFF\n6 8 0\n1 0 0\n");
  sandbox.write_file("empty.off", "OFF\n0 0 0\n");
  sandbox.write_file("nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n");
  sandbox.write_file("mesh.xyz", "not a mesh\n");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"mesh missing.obj --texture solid:marble -o out", "missing.obj"},
      {"mesh mesh.xyz --texture solid:marble -o out", "mesh.xyz"},
      {"mesh broken.off --texture solid:marble -o out", "broken.off"},
      {"mesh empty.off --texture solid:marble -o out", "empty.off"},
      {"mesh nan.off --texture solid:marble -o out", "nan.off"},
      {"mesh octa.off --texture solid:nope -o out", "nope"},
      {"mesh octa.off --texture noise:marble -o out", "noise"},
      {"mesh octa.off --texture solid:marble --size 100000 -o out", "--size"},
      {"mesh octa.off --texture solid:marble --format fbx -o out", "fbx"},
      {"mesh octa.off --texture solid:marble --mtl maya -o out", "maya"},
      {"mesh octa.off --texture solid:marble --set nope=1 -o out", "nope"},
  };
  for (const auto& [arguments, names] : cases) {
    const std::string line = testing::expect_refused(sandbox, arguments);
    EXPECT_NE(line.find(names), std::string::npos) << arguments << ": " << line;
  }
}

}  // namespace
}  // namespace texgen::cli
