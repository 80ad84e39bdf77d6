// `texgen rd`: a tileable set on a small domain, its manifest, --list, and bad input refused
// in one line with nothing written.

#include <gtest/gtest.h>

#include <cmath>

#include "cli_test_support.hpp"

namespace texgen::cli::testing {
namespace {

TEST(CliRd, SpotsWriteATileableSetWithTheWavelengthInTheManifest) {
  const Sandbox sandbox;
  const RunResult result = sandbox.run("--quiet rd spots --size 64 --set domain=40 -o out");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* file : {"spots_basecolor.png", "spots_height.png", "spots_normal.png",
                           "spots_displacement.exr", "spots.json"}) {
    EXPECT_TRUE(std::filesystem::exists(sandbox.work() / "out" / file)) << file;
  }
  const nlohmann::json manifest = read_json(sandbox.work() / "out" / "spots.json");
  EXPECT_EQ(manifest["generator"], "rd:spots");
  EXPECT_EQ(manifest["tileable"], true);
  const nlohmann::json& rd = manifest["reaction_diffusion"];
  EXPECT_NEAR(rd["wavelength"].get<double>(), 9.95, 0.01);
  EXPECT_NEAR(rd["wavelength_texels"].get<double>(), 9.95 / 40.0 * 64.0, 0.02);
  EXPECT_TRUE(rd["stages"][0].contains("scheme"));
  EXPECT_TRUE(rd["stages"][0].contains("why"));
  EXPECT_TRUE(rd["stages"][0].contains("residual"));
}

TEST(CliRd, ListNamesEverySystemAndPreset) {
  const Sandbox sandbox;
  const RunResult result = sandbox.run("rd --list");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* name : {"spots:", "stripes:", "gray-scott:", "cascade:", "gray-scott-coral"}) {
    EXPECT_NE(result.out.find(name), std::string::npos) << name;
  }
}

TEST(CliRd, BadInputIsRefusedInOneLineWithNothingWritten) {
  const Sandbox sandbox;
  EXPECT_NE(expect_refused(sandbox, "rd spots --set beta=12 -o out").find("Turing"),
            std::string::npos);
  expect_refused(sandbox, "rd zebra -o out");
  expect_refused(sandbox, "rd --preset no-such-preset -o out");
  expect_refused(sandbox, "rd spots --set rate=-1 -o out");
  expect_refused(sandbox, "rd spots --set colour=1 -o out");
  expect_refused(sandbox, "rd spots --set domain=100000 -o out");
  expect_refused(sandbox, "rd spots --mesh no-such-file.obj -o out");
  EXPECT_NE(
      expect_refused(sandbox, "rd spots --mesh no-such-file.obj --mtl maya -o out").find("maya"),
      std::string::npos);
  // Varying values: a bad source, an end out of range, a stable end, a missing map.
  EXPECT_NE(expect_refused(sandbox, "rd spots --set rate=0.01..0.02@colour -o out").find("colour"),
            std::string::npos);
  expect_refused(sandbox, "rd spots --set beta=12.1..17@height -o out");
  EXPECT_NE(expect_refused(sandbox, "rd spots --set beta=11.5..12.4@height -o out").find("11.5"),
            std::string::npos);
  expect_refused(sandbox, "rd spots --set rate=0.01..0.02@map:no-such.png -o out");
  expect_refused(sandbox, "rd spots --set rate=0.01..0.02@curvature -o out");  // no mesh
}

TEST(CliRd, AVaryingParameterIsRecordedWithItsWavelengthRange) {
  const Sandbox sandbox;
  const RunResult result = sandbox.run(
      "--quiet rd spots --size 32 --set domain=30 --set rate=0.02..0.04@height:y -o out");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json manifest = read_json(sandbox.work() / "out" / "spots.json");
  const nlohmann::json& rd = manifest["reaction_diffusion"];
  EXPECT_EQ(manifest["parameters"]["rate"]["from"], "height");
  EXPECT_EQ(manifest["parameters"]["rate"]["high"], 0.04);
  ASSERT_TRUE(rd.contains("wavelength_range"));
  EXPECT_NEAR(rd["wavelength_range"][1].get<double>() / rd["wavelength_range"][0].get<double>(),
              std::sqrt(2.0), 1e-6);
  EXPECT_EQ(rd["stages"][0]["kernel"], "csr-varying");
}

}  // namespace
}  // namespace texgen::cli::testing
