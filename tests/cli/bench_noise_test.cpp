// `texgen bench noise`: a tiny run writes every figure as a positive JSON number (the libnoise
// ones may be null only when built without libnoise) with the run's setup; a bad --passes is a
// one-line error that writes nothing. No timing assertions.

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
  const testing::RunResult result =
      sandbox.run("--quiet bench noise --points 4096 --repeats 1 --passes 2 --json out.json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("2-thread speed-up"), std::string::npos) << result.out;

  const nlohmann::json json = read_json(sandbox.work() / "out.json");
  for (const char* key :
       {"fbm4_msps_1t", "fbm4_msps_2t", "gradient_cost_ratio", "single_point_msps_1t"}) {
    ASSERT_TRUE(json.contains(key)) << key;
    ASSERT_TRUE(json[key].is_number()) << key << ": " << json[key];
    EXPECT_GT(json[key].get<double>(), 0.0) << key;
  }
  for (const char* key : {"libnoise_msps_1t", "ratio_vs_libnoise", "single_point_vs_libnoise"}) {
    ASSERT_TRUE(json.contains(key)) << key;
    if (!json[key].is_null()) {
      EXPECT_GT(json[key].get<double>(), 0.0) << key;
    }
  }
  EXPECT_EQ(json["points"], 4096);
  EXPECT_EQ(json["repeats"], 1);
  EXPECT_EQ(json["batch_passes"], 2);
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
