// `texgen preview`: images of the requested size and format, AOVs, direct mode, turntables
// and contact sheets.

#include <gtest/gtest.h>

#include <cmath>

#include "cli_test_support.hpp"

namespace texgen::cli {
namespace {

using testing::decode;
using testing::Sandbox;

/// A sandbox holding a small marble texture set in set/.
struct PreviewSandbox : Sandbox {
  PreviewSandbox() {
    const testing::RunResult made = run("--quiet solid marble --size 32 -o set");
    EXPECT_EQ(made.exit_code, 0) << made.err;
  }
};

TEST(CliPreview, WritesAPngOfTheRequestedSize) {
  PreviewSandbox sandbox;
  const testing::RunResult result = sandbox.run("preview set --size 48x32 -o out.png");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("wrote out.png"), std::string::npos) << result.out;
  const testing::DecodedImage image = decode(sandbox.work() / "out.png");
  EXPECT_EQ(image.format, "png");
  EXPECT_EQ(image.spec.width, 48);
  EXPECT_EQ(image.spec.height, 32);
  EXPECT_EQ(image.spec.format, OIIO::TypeDesc::UINT8);
  // The sphere is in the middle, lit; the corner is background.
  const std::vector<float> centre = testing::crop(image, 24, 16, 1, 1);
  const std::vector<float> corner = testing::crop(image, 0, 0, 1, 1);
  EXPECT_GT(centre[0], corner[0] + 0.2f);
}

TEST(CliPreview, ExrIsLinearAndPngIsItsSrgbEncoding) {
  PreviewSandbox sandbox;
  ASSERT_EQ(sandbox.run("--quiet preview set --size 24 -o a.exr").exit_code, 0);
  ASSERT_EQ(sandbox.run("--quiet preview set --size 24 -o a.png").exit_code, 0);
  const testing::DecodedImage exr = decode(sandbox.work() / "a.exr");
  const testing::DecodedImage png = decode(sandbox.work() / "a.png");
  EXPECT_EQ(exr.spec.format, OIIO::TypeDesc::FLOAT);
  ASSERT_EQ(exr.values.size(), png.values.size());
  for (std::size_t i = 0; i < exr.values.size(); ++i) {
    const double c = std::clamp(static_cast<double>(exr.values[i]), 0.0, 1.0);
    const double srgb = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
    EXPECT_NEAR(png.values[i], srgb, 0.51 / 255.0) << i;
  }
}

TEST(CliPreview, AovsDirectModeAndQuietOutput) {
  PreviewSandbox sandbox;
  const testing::RunResult result = sandbox.run(
      "--quiet preview set --direct --mesh plane --size 16 --aov normal,depth -o p.png");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, "");
  EXPECT_TRUE(std::filesystem::exists(sandbox.work() / "p.png"));
  const testing::DecodedImage normal = decode(sandbox.work() / "p_normal.exr");
  EXPECT_EQ(normal.spec.nchannels, 3);
  EXPECT_EQ(decode(sandbox.work() / "p_depth.exr").spec.nchannels, 1);
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "p_uv.exr"));
}

TEST(CliPreview, MeshesWithoutUvsAreShownDirectOrTriplanar) {
  PreviewSandbox sandbox;
  sandbox.write_file("nouv.off", "OFF\n4 2 0\n-1 -1 0\n1 -1 0\n1 1 0\n-1 1 0\n3 0 1 2\n3 0 2 3\n");
  // A solid set defaults to direct, an image-made one to triplanar; both show the texture.
  for (const char* extra : {"", " --projection triplanar"}) {
    const testing::RunResult result = sandbox.run(std::string("--quiet preview set --mesh nouv.off "
                                                              "--size 24 --aov albedo -o d.exr") +
                                                  extra);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    const testing::DecodedImage albedo = decode(sandbox.work() / "d_albedo.exr");
    const std::vector<float> a = testing::crop(albedo, 8, 12, 1, 1);
    const std::vector<float> b = testing::crop(albedo, 16, 12, 1, 1);
    EXPECT_GT(a[0], 0.0f) << extra;
    EXPECT_NE(a, b) << extra << ": the pattern varies";
  }
  nlohmann::json manifest = testing::read_json(sandbox.work() / "set" / "marble.json");
  manifest["generator"] = "synthesis:image";
  sandbox.write_file("set/marble.json", manifest.dump());
  const testing::RunResult result =
      sandbox.run("--quiet preview set --mesh nouv.off --size 24 -o t.png");
  EXPECT_EQ(result.exit_code, 0) << result.err;
}

TEST(CliPreview, TurntableWritesNumberedFramesThatDiffer) {
  PreviewSandbox sandbox;
  ASSERT_EQ(sandbox.run("--quiet preview set --size 16 --turntable 3 -o t.png").exit_code, 0);
  for (const char* name : {"t_0000.png", "t_0001.png", "t_0002.png"}) {
    EXPECT_TRUE(std::filesystem::exists(sandbox.work() / name)) << name;
  }
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "t.png"));
  EXPECT_NE(decode(sandbox.work() / "t_0000.png").values,
            decode(sandbox.work() / "t_0001.png").values);
}

TEST(CliPreview, SheetPutsPlaneSphereAndMeshSideBySide) {
  PreviewSandbox sandbox;
  sandbox.write_file("tri.obj",
                     "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0.5 1\nf 1/1 2/2 3/3\n");
  ASSERT_EQ(sandbox.run("--quiet preview set --size 20x16 --sheet -o s.png").exit_code, 0);
  EXPECT_EQ(decode(sandbox.work() / "s.png").spec.width, 40);
  ASSERT_EQ(
      sandbox.run("--quiet preview set --size 20x16 --sheet --mesh tri.obj -o m.png").exit_code, 0);
  EXPECT_EQ(decode(sandbox.work() / "m.png").spec.width, 60);
}

TEST(CliPreview, LightFileReplacesTheStudioLights) {
  PreviewSandbox sandbox;
  sandbox.write_file("dark.json", R"({"global_ambient": 0, "lights": []})");
  ASSERT_EQ(sandbox.run("--quiet preview set --size 16 --lights dark.json -o d.exr").exit_code, 0);
  const testing::DecodedImage image = decode(sandbox.work() / "d.exr");
  const std::vector<float> centre = testing::crop(image, 8, 8, 1, 1);
  EXPECT_EQ(centre[0], 0.0f) << "no light at all: black";
}

}  // namespace
}  // namespace texgen::cli
