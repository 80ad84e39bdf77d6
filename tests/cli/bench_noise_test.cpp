// `texgen bench noise`: a tiny run writes every figure as a positive JSON number (the libnoise
// ones may be null only when built without libnoise) with the run's setup, including the
// 1000-wide grid and surface sets; a bad --passes or a missing --mesh is a one-line error that
// writes nothing. No timing assertions.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "cli_test_support.hpp"

namespace texgen::cli {
namespace {

using testing::read_json;
using testing::Sandbox;

TEST(CliBenchNoise, TinyRunWritesPositiveFiguresAndItsSetup) {
  Sandbox sandbox;
  const testing::RunResult result = sandbox.run(
      "--quiet bench noise --points 4096 --positions 3000 --repeats 1 --passes 2 --json out.json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("2-thread speed-up"), std::string::npos) << result.out;

  const nlohmann::json json = read_json(sandbox.work() / "out.json");
  for (const char* key :
       {"fbm4_msps_1t", "fbm4_msps_2t", "gradient_cost_ratio", "single_point_msps_1t",
        "fbm4_msps_1t_grid1000", "fbm4_msps_1t_surface"}) {
    ASSERT_TRUE(json.contains(key)) << key;
    ASSERT_TRUE(json[key].is_number()) << key << ": " << json[key];
    EXPECT_GT(json[key].get<double>(), 0.0) << key;
  }
  for (const char* key : {"libnoise_msps_1t", "ratio_vs_libnoise", "single_point_vs_libnoise",
                          "libnoise_msps_1t_grid1000", "libnoise_msps_1t_surface",
                          "ratio_vs_libnoise_grid1000", "ratio_vs_libnoise_surface"}) {
    ASSERT_TRUE(json.contains(key)) << key;
    if (!json[key].is_null()) {
      EXPECT_GT(json[key].get<double>(), 0.0) << key;
    }
  }
  EXPECT_EQ(json["points"], 4096);
  EXPECT_EQ(json["repeats"], 1);
  EXPECT_EQ(json["batch_passes"], 2);
  // The sandbox is not the checkout: the surface set falls back to the built-in torus.
  EXPECT_EQ(json["positions_points"], 3000);
  EXPECT_EQ(json["surface_mesh"], "built-in torus");
  EXPECT_GE(json["surface_atlas_size"].get<int>(), 256);
}

TEST(CliBenchNoise, AMissingMeshAskedForIsOneLineAndWritesNothing) {
  Sandbox sandbox;
  const testing::RunResult result =
      sandbox.run("bench noise --points 64 --repeats 1 --mesh no-such.obj --json out.json");
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("no-such.obj"), std::string::npos) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "out.json"));
}

TEST(CliBenchNoise, PassesOutOfRangeIsOneLineAndWritesNothing) {
  Sandbox sandbox;
  const testing::RunResult result = sandbox.run("bench noise --passes 0 --json out.json");
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("--passes"), std::string::npos) << result.err;
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "out.json"));
}

}  // namespace
}  // namespace texgen::cli
