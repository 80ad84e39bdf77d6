// `texgen bench render`: a tiny run on the built-in sphere writes every figure as positive
// JSON numbers (povray_s null only with a note), the two charts and the comparison images;
// a missing mesh is a one-line error. No timing assertions.

#include <gtest/gtest.h>

#include <string>

#include "cli_test_support.hpp"

namespace texgen::cli {
namespace {

using testing::read_json;
using testing::read_text;
using testing::Sandbox;

constexpr const char* kTinyRun =
    "--quiet bench render --mesh sphere --ray-size 512 --preview-size 32 --map-size 64 "
    "--compare-size 32 --compare-repeats 1 --repeats 5 --chart-size 16 --reference-spp 16 "
    "--bake-sizes 32,64 --no-install";

TEST(CliBenchRender, TinyRunWritesPositiveFiguresChartsAndImages) {
  Sandbox sandbox;
  const testing::RunResult result =
      sandbox.run(std::string(kTinyRun) +
                  " --json out.json --chart-spp spp.svg --chart-direct direct.svg --images images");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("primary_mrays_1t"), std::string::npos) << result.out;

  const nlohmann::json json = read_json(sandbox.work() / "out.json");
  for (const char* key : {"primary_mrays_1t", "shadow_mrays_1t", "primary_mrays_2t",
                          "shadow_mrays_2t", "preview_1024_s", "texgen_same_scene_s"}) {
    ASSERT_TRUE(json.contains(key)) << key;
    ASSERT_TRUE(json[key].is_number()) << key << ": " << json[key];
    EXPECT_GT(json[key].get<double>(), 0.0) << key;
  }
  ASSERT_TRUE(json.contains("povray_s"));
  ASSERT_TRUE(json.contains("ratio_vs_povray"));
  if (json["povray_s"].is_null()) {
    EXPECT_TRUE(json["ratio_vs_povray"].is_null());
    EXPECT_FALSE(json["same_scene"]["povray_note"].get<std::string>().empty());
  } else {
    EXPECT_GT(json["povray_s"].get<double>(), 0.0);
    EXPECT_GT(json["ratio_vs_povray"].get<double>(), 0.0);
  }
  EXPECT_EQ(json["rays"]["primary_rays"], 512 * 512);
  EXPECT_EQ(json["spp_chart"]["rows"].size(), 6u);
  EXPECT_EQ(json["direct_chart"]["rows"].size(), 4u);  // direct 1 and 4 spp, 2 bake sizes

  for (const char* chart : {"spp.svg", "direct.svg"}) {
    const std::string svg = read_text(sandbox.work() / chart);
    EXPECT_NE(svg.find("<svg"), std::string::npos) << chart;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << chart;
  }
  EXPECT_TRUE(std::filesystem::exists(sandbox.work() / "images" / "preview_sphere.png"));
  const std::string pair = json["povray_s"].is_null() ? "texgen_only.png" : "texgen_vs_povray.png";
  const testing::DecodedImage image = testing::decode(sandbox.work() / "images" / pair);
  EXPECT_EQ(image.spec.height, 32);
  EXPECT_EQ(image.spec.width, json["povray_s"].is_null() ? 32 : 64);
}

TEST(CliBenchRender, MissingPovrayGivesNullNotANumber) {
  Sandbox sandbox;
  const testing::RunResult result = sandbox.run(
      "--quiet bench render --mesh sphere --ray-size 16 --preview-size 16 --map-size 32 "
      "--compare-size 16 --compare-repeats 1 --repeats 1 --povray ./no-such-povray --json o.json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json json = read_json(sandbox.work() / "o.json");
  EXPECT_TRUE(json["povray_s"].is_null());
  EXPECT_TRUE(json["ratio_vs_povray"].is_null());
  EXPECT_NE(json["same_scene"]["povray_note"].get<std::string>().find("no-such-povray"),
            std::string::npos);
  EXPECT_NE(result.err.find("povray_s is null"), std::string::npos) << result.err;
}

TEST(CliBenchRender, MissingMeshIsAOneLineError) {
  Sandbox sandbox;
  const testing::RunResult result = sandbox.run("bench render --mesh missing.obj");
  EXPECT_NE(result.exit_code, 0);
  ASSERT_EQ(result.error_lines().size(), 1u) << result.err;
  EXPECT_NE(result.err.find("missing.obj"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("--mesh"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "missing.obj"));
}

}  // namespace
}  // namespace texgen::cli
