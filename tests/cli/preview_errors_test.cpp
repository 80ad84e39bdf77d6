// Every bad input of `texgen preview`: one line `texgen: ...` on stderr, a non-zero exit,
// and no image (not even a half-written one).

#include <gtest/gtest.h>

#include "cli_test_support.hpp"

namespace texgen::cli {
namespace {

using testing::expect_refused;
using testing::Sandbox;

struct PreviewSandbox : Sandbox {
  PreviewSandbox() { EXPECT_EQ(run("--quiet solid marble --size 16 -o set").exit_code, 0); }
};

TEST(CliPreviewErrors, MissingOrEmptySetFolderIsRefused) {
  PreviewSandbox sandbox;
  EXPECT_NE(expect_refused(sandbox, "preview nowhere -o a.png").find("nowhere"), std::string::npos);
  std::filesystem::create_directory(sandbox.work() / "empty");
  expect_refused(sandbox, "preview empty -o a.png");
}

TEST(CliPreviewErrors, MissingAndMismatchedMapsAreRefused) {
  PreviewSandbox sandbox;
  ASSERT_EQ(sandbox.run("--quiet solid marble --size 8 -o small").exit_code, 0);
  std::filesystem::copy_file(sandbox.work() / "small" / "marble_height.png",
                             sandbox.work() / "set" / "marble_height.png",
                             std::filesystem::copy_options::overwrite_existing);
  std::string line = expect_refused(sandbox, "preview set -o a.png");
  EXPECT_NE(line.find("same size"), std::string::npos) << line;
  std::filesystem::remove(sandbox.work() / "set" / "marble_normal.png");
  line = expect_refused(sandbox, "preview set -o a.png");
  EXPECT_NE(line.find("marble_normal.png"), std::string::npos) << line;
}

TEST(CliPreviewErrors, MalformedLightFilesAreRefused) {
  PreviewSandbox sandbox;
  sandbox.write_file("broken.json", "{ lights: ");
  expect_refused(sandbox, "preview set --lights broken.json -o a.png");
  sandbox.write_file("typo.json",
                     R"({"lights": [{"type": "point", "position": [0, 0, 5], "colour": 1}]})");
  const std::string line = expect_refused(sandbox, "preview set --lights typo.json -o a.png");
  EXPECT_NE(line.find("colour"), std::string::npos) << line;
  expect_refused(sandbox, "preview set --lights missing.json -o a.png");
}

TEST(CliPreviewErrors, LightInsideTheMeshIsRefused) {
  PreviewSandbox sandbox;
  sandbox.write_file("inside.json",
                     R"({"lights": [{"type": "point", "name": "bulb", "position": [0, 0, 0]}]})");
  const std::string line = expect_refused(sandbox, "preview set --lights inside.json -o a.png");
  EXPECT_NE(line.find("bulb"), std::string::npos) << line;
  EXPECT_NE(line.find("inside the mesh"), std::string::npos) << line;
}

TEST(CliPreviewErrors, EmptySceneAndMeshWithoutUvsAreRefused) {
  PreviewSandbox sandbox;
  sandbox.write_file("nouv.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  // Without uvs the default is direct (or triplanar); asking for uvs is refused.
  std::string line =
      expect_refused(sandbox, "preview set --projection uv --mesh nouv.off -o a.png");
  EXPECT_NE(line.find("has no uvs"), std::string::npos) << line;
  line = expect_refused(sandbox, "preview set --projection box -o a.png");
  EXPECT_NE(line.find("triplanar"), std::string::npos) << line;
  line = expect_refused(sandbox, "preview set --direct --projection uv -o a.png");
  EXPECT_NE(line.find("--direct"), std::string::npos) << line;
  expect_refused(sandbox, "preview set --projection triplanar --triplanar-sharpness 0 -o a.png");
  expect_refused(sandbox, "preview set --projection triplanar --texture-scale -1 -o a.png");
  sandbox.write_file("empty.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
  expect_refused(sandbox, "preview set --direct --mesh empty.off -o a.png");
}

TEST(CliPreviewErrors, ZeroSizeImagesAndBadOutputsAreRefused) {
  PreviewSandbox sandbox;
  for (const char* size : {"0x10", "10x0", "0", "-4", "axb", "10x", "16385x4"}) {
    const std::string line =
        expect_refused(sandbox, std::string("preview set --size ") + size + " -o a.png");
    EXPECT_NE(line.find("--size"), std::string::npos) << line;
  }
  expect_refused(sandbox, "preview set --spp 0 -o a.png");
  expect_refused(sandbox, "preview set -o a.jpg");
  expect_refused(sandbox, "preview set -o no/such/folder/a.png");
  expect_refused(sandbox, "preview set");
}

TEST(CliPreviewErrors, DirectModeNeedsASolidGenerator) {
  PreviewSandbox sandbox;
  nlohmann::json manifest = testing::read_json(sandbox.work() / "set" / "marble.json");
  manifest["generator"] = "synthesis:image";
  sandbox.write_file("set/marble.json", manifest.dump());
  const std::string line = expect_refused(sandbox, "preview set --direct -o a.png");
  EXPECT_NE(line.find("--direct"), std::string::npos) << line;
  EXPECT_NE(line.find("synthesis:image"), std::string::npos) << line;
}

TEST(CliPreviewErrors, TriplanarRefusesAnAtlas) {
  PreviewSandbox sandbox;
  sandbox.write_file("nouv.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  nlohmann::json manifest = testing::read_json(sandbox.work() / "set" / "marble.json");
  manifest["generator"] = "rd:spots";
  manifest["uv_layout"] = nlohmann::json::object();
  manifest["mesh"] = {{"source", "cow.obj"}};
  sandbox.write_file("set/marble.json", manifest.dump());
  const std::string line = expect_refused(sandbox, "preview set --mesh nouv.off -o a.png");
  EXPECT_NE(line.find("atlas of cow.obj"), std::string::npos) << line;
}

}  // namespace
}  // namespace texgen::cli
