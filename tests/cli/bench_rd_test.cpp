// `texgen bench rd`: --help describes it; a tiny quick run (no bunny) writes the throughput
// figures as positive JSON numbers, the bunny keys as null, and the chart; a missing mesh is a
// one-line error that writes nothing. No timing assertions.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_test_support.hpp"

namespace texgen::cli {
namespace {

using testing::read_json;
using testing::read_text;
using testing::Sandbox;

std::string shared_mesh(const char* file) {
  return (std::filesystem::path(TEXGEN_SHARED_DATA) / "meshes" / file).string();
}

TEST(CliBenchRd, HelpNamesTheFigures) {
  Sandbox sandbox;
  const testing::RunResult result = sandbox.run("bench rd --help");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* option : {"--json", "--chart", "--quick", "--mesh", "--no-bunny"}) {
    EXPECT_NE(result.out.find(option), std::string::npos) << option;
  }
}

TEST(CliBenchRd, TinyQuickRunWritesPositiveFiguresAndTheChart) {
  const std::string mesh = shared_mesh("sphere.off");
  if (!std::filesystem::exists(mesh)) GTEST_SKIP() << "no shared test data at " << mesh;
  Sandbox sandbox;
  const testing::RunResult result = sandbox.run(
      "--quiet bench rd --quick --no-bunny --repeats 1 --grid-size 32 "
      "--mesh-vertices 2000 --mesh " +
      testing::quoted(mesh) + " --json out.json --chart chart.svg");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("grid-stencil"), std::string::npos) << result.out;
  const nlohmann::json json = read_json(sandbox.work() / "out.json");
  for (const char* key :
       {"grid_cups_1t", "grid_reference_cups_1t", "mesh_vups_1t", "mesh_reference_vups_1t"}) {
    ASSERT_TRUE(json.contains(key)) << key;
    ASSERT_TRUE(json[key].is_number()) << key << ": " << json[key];
    EXPECT_GT(json[key].get<double>(), 0.0) << key;
  }
  for (const char* key : {"bunny_spots_s", "predicted_spots", "measured_spots"}) {
    ASSERT_TRUE(json.contains(key)) << key;
    EXPECT_TRUE(json[key].is_null()) << key;
  }
  EXPECT_EQ(json["grid"]["kernel"], "grid-stencil");
  EXPECT_EQ(json["mesh"]["kernel"], "mesh-ell");
  EXPECT_LT(json["grid"]["max_relative_difference"].get<double>(), 1e-10);
  EXPECT_LT(json["mesh"]["max_relative_difference"].get<double>(), 1e-10);
  ASSERT_FALSE(json["chart"]["rows"].empty());
  for (const auto& row : json["chart"]["rows"]) EXPECT_GT(row["error"].get<double>(), 0.0);
  const std::string svg = read_text(sandbox.work() / "chart.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("relative L2"), std::string::npos);
}

TEST(CliBenchRd, AMissingMeshIsOneLineAndWritesNothing) {
  Sandbox sandbox;
  const testing::RunResult result =
      sandbox.run("--quiet bench rd --mesh no-such.obj --json out.json");
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("no-such.obj"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "out.json"));
}

}  // namespace
}  // namespace texgen::cli
