// `texgen bench set`: a tiny run writes every figure as a positive JSON number (POV-Ray's
// null only with a note saying why), the level table when asked, and bad sizes are one-line
// errors. No timing assertions.

#include <gtest/gtest.h>

#include <string>

#include "cli_test_support.hpp"

namespace texgen::cli {
namespace {

using testing::read_json;
using testing::Sandbox;

TEST(CliBenchSet, TinyRunWritesEveryFigure) {
  Sandbox sandbox;
  const testing::RunResult result = sandbox.run(
      "--quiet --threads 2 bench set --size 64 --large-size 128 --repeats 1 --levels "
      "--no-install --json out.json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json json = read_json(sandbox.work() / "out.json");
  for (const char* key : {"set_64_bake_s", "set_64_write_s", "set_64_wall_s", "set_64_process_s",
                          "set_128_wall_s", "set_128_peak_mb", "startup_s"}) {
    ASSERT_TRUE(json.contains(key)) << key;
    EXPECT_GT(json[key].get<double>(), 0.0) << key;
  }
  EXPECT_GT(json["set_64_bytes"].get<double>(), 0.0);
  if (json["povray_64_s"].is_null()) {
    EXPECT_FALSE(json["povray_note"].get<std::string>().empty());
  } else {
    EXPECT_GT(json["povray_64_s"].get<double>(), 0.0);
  }
  ASSERT_EQ(json["levels"]["png"].size(), 10u);
  ASSERT_EQ(json["levels"]["exr"].size(), 5u);
  EXPECT_GT(json["levels"]["png"][0]["basecolor_bytes"].get<double>(),
            json["levels"]["png"][9]["basecolor_bytes"].get<double>())
      << "level 0 stores, level 9 compresses";
  EXPECT_NE(result.out.find("bench set: granite 64x64"), std::string::npos) << result.out;
}

TEST(CliBenchSet, BadSizesAreOneLineErrors) {
  Sandbox sandbox;
  for (const char* arguments :
       {"bench set --size 0", "bench set --large-size 40000", "bench set --repeats 0"}) {
    testing::expect_refused(sandbox, arguments);
  }
}

}  // namespace
}  // namespace texgen::cli
