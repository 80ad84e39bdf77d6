// `texgen solid`: the texture set it writes, its manifest, and its determinism, region and
// tiling guarantees, checked on the decoded files.

#include <gtest/gtest.h>

#include <cmath>

#include "cli_test_support.hpp"

namespace texgen::cli {
namespace {

using testing::decode;
using testing::DecodedImage;
using testing::map_suffixes;
using testing::read_json;
using testing::read_text;
using testing::Sandbox;

void expect_success(const testing::RunResult& result) {
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "") << "nothing on stderr when it is not a terminal";
}

TEST(CliSolid, MarbleSetHasFiveReadableFilesInTheDocumentedFormats) {
  Sandbox sandbox;
  expect_success(sandbox.run("solid marble --size 64 -o out"));
  EXPECT_EQ(sandbox.entries(),
            (std::vector<std::string>{"out", "out/marble.json", "out/marble_basecolor.png",
                                      "out/marble_displacement.exr", "out/marble_height.png",
                                      "out/marble_normal.png"}));
  struct Expected {
    const char* suffix;
    const char* format;
    OIIO::TypeDesc type;
    int channels;
  };
  for (const Expected& e : {Expected{"_basecolor.png", "png", OIIO::TypeDesc::UINT8, 3},
                            Expected{"_height.png", "png", OIIO::TypeDesc::UINT16, 1},
                            Expected{"_normal.png", "png", OIIO::TypeDesc::UINT8, 3},
                            Expected{"_displacement.exr", "openexr", OIIO::TypeDesc::FLOAT, 1}}) {
    const DecodedImage image = decode(sandbox.work() / "out" / (std::string("marble") + e.suffix));
    EXPECT_EQ(image.format, e.format) << e.suffix;
    EXPECT_EQ(image.spec.format, e.type) << e.suffix;
    EXPECT_EQ(image.spec.nchannels, e.channels) << e.suffix;
    EXPECT_EQ(image.spec.width, 64) << e.suffix;
    EXPECT_EQ(image.spec.height, 64) << e.suffix;
  }
  EXPECT_EQ(decode(sandbox.work() / "out" / "marble_basecolor.png")
                .spec.get_string_attribute("oiio:ColorSpace"),
            "sRGB");
}

TEST(CliSolid, SuccessSaysWhatWasWrittenUnlessQuiet) {
  Sandbox sandbox;
  const testing::RunResult loud = sandbox.run("solid wood --size 32 -o out");
  expect_success(loud);
  EXPECT_EQ(loud.out.rfind("wrote out/wood_", 0), 0u) << loud.out;
  EXPECT_NE(loud.out.find("32x32"), std::string::npos) << loud.out;
  const testing::RunResult quiet = sandbox.run("--quiet solid wood --size 32 -o quiet");
  expect_success(quiet);
  EXPECT_EQ(quiet.out, "");
}

TEST(CliSolid, ManifestRecordsEverythingNeededToReproduceTheSet) {
  Sandbox sandbox;
  expect_success(sandbox.run("solid marble --size 32 --seed 5 -o out"));
  const nlohmann::json m = read_json(sandbox.work() / "out" / "marble.json");
  EXPECT_EQ(m.at("generator"), "solid:marble");
  EXPECT_TRUE(m.at("version").is_string());
  EXPECT_EQ(m.at("seed"), 5);
  EXPECT_TRUE(m.at("parameters").is_object());
  EXPECT_GT(m.at("parameters").size(), 3u) << "defaults included";
  EXPECT_EQ(m.at("size"), 32);
  EXPECT_EQ(m.at("tileable"), false);
  EXPECT_EQ(m.at("region"), (nlohmann::json{{"x", 0}, {"y", 0}, {"width", 32}, {"height", 32}}));
  EXPECT_EQ(m.at("extent"), 1.0);
  EXPECT_TRUE(m.at("timings_ms").at("bake").is_number());
  EXPECT_TRUE(m.at("timings_ms").at("bake_and_write").is_number());
  EXPECT_EQ(m.at("command_line").back(), "out");
  EXPECT_EQ(m.at("file_bytes").at("basecolor"),
            std::filesystem::file_size(sandbox.work() / "out" / "marble_basecolor.png"));
  EXPECT_EQ(m.at("compression"), (nlohmann::json{{"png_level", 2}, {"exr", "none"}}));
  EXPECT_EQ(m.at("files").at("height"), "marble_height.png");
  EXPECT_EQ(m.at("color_spaces").at("basecolor"), "sRGB");
  EXPECT_GT(m.at("height_encoding").at("scale").get<double>(), 0.0);
}

TEST(CliSolid, LargestSeedIsAcceptedAndRecordedExactly) {
  Sandbox sandbox;
  expect_success(sandbox.run("solid marble --size 4 --seed 18446744073709551615 -o out"));
  EXPECT_EQ(read_json(sandbox.work() / "out" / "marble.json").at("seed").get<std::uint64_t>(),
            18446744073709551615ull);
}

TEST(CliSolid, DefaultSizeIs1024) {
  Sandbox sandbox;
  expect_success(sandbox.run("solid marble --region 1000,1000,2,3 -o out"));
  const nlohmann::json m = read_json(sandbox.work() / "out" / "marble.json");
  EXPECT_EQ(m.at("size"), 1024);
  EXPECT_EQ(decode(sandbox.work() / "out" / "marble_height.png").spec.width, 2);
}

TEST(CliSolid, NameChangesTheFilePrefix) {
  Sandbox sandbox;
  expect_success(sandbox.run("solid wood --size 8 --name plank -o out"));
  EXPECT_TRUE(std::filesystem::exists(sandbox.work() / "out" / "plank_normal.png"));
  EXPECT_TRUE(std::filesystem::exists(sandbox.work() / "out" / "plank.json"));
}

TEST(CliSolid, OneAndTwoThreadsWriteIdenticalBytes) {
  Sandbox sandbox;
  expect_success(sandbox.run("--threads 1 solid granite --size 96 --seed 3 -o one"));
  expect_success(sandbox.run("--threads 2 solid granite --size 96 --seed 3 -o two"));
  for (const std::string& suffix : map_suffixes()) {
    const std::string one = read_text(sandbox.work() / "one" / ("granite" + suffix));
    const std::string two = read_text(sandbox.work() / "two" / ("granite" + suffix));
    EXPECT_FALSE(one.empty()) << suffix;
    EXPECT_TRUE(one == two) << suffix << " differs between 1 and 2 threads";
  }
}

TEST(CliSolid, SeedChangesTheTexture) {
  Sandbox sandbox;
  expect_success(sandbox.run("solid clouds --size 32 --seed 1 -o a"));
  expect_success(sandbox.run("solid clouds --size 32 --seed 2 -o b"));
  EXPECT_NE(decode(sandbox.work() / "a" / "clouds_displacement.exr").values,
            decode(sandbox.work() / "b" / "clouds_displacement.exr").values);
}

TEST(CliSolid, RegionEqualsTheCropOfTheFullImage) {
  Sandbox sandbox;
  expect_success(sandbox.run("solid marble --size 80 --seed 9 -o full"));
  expect_success(sandbox.run("solid marble --size 80 --seed 9 --region 13,21,40,30 -o part"));
  for (const std::string& suffix : map_suffixes()) {
    const DecodedImage full = decode(sandbox.work() / "full" / ("marble" + suffix));
    const DecodedImage part = decode(sandbox.work() / "part" / ("marble" + suffix));
    ASSERT_EQ(part.spec.width, 40) << suffix;
    ASSERT_EQ(part.spec.height, 30) << suffix;
    EXPECT_TRUE(testing::crop(full, 13, 21, 40, 30) == part.values) << suffix;
  }
}

/// Largest |a - b| over two equally sized value arrays.
float max_difference(const std::vector<float>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  float worst = 0.0f;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    worst = std::max(worst, std::abs(a[i] - b[i]));
  }
  return worst;
}

// A tile that wraps is one period of a periodic field: rendering the same field over twice
// the extent (same period, same texel spacing) must show the tile repeated 2x2. The texels
// of the second copy lie one period further along x and/or y, so they test the wrap itself.
TEST(CliSolid, TileableTileRepeatsSeamlesslyAcrossItsEdges) {
  Sandbox sandbox;
  constexpr int kSize = 48;
  expect_success(sandbox.run("solid marble --size 48 --seed 4 --tileable -o tile"));
  expect_success(
      sandbox.run("solid marble --size 96 --extent 2 --seed 4 --tile-period 1 -o twice"));
  expect_success(sandbox.run("solid marble --size 96 --extent 2 --seed 4 -o aperiodic"));
  EXPECT_EQ(read_json(sandbox.work() / "tile" / "marble.json").at("tileable"), true);
  EXPECT_EQ(read_json(sandbox.work() / "twice" / "marble.json").at("tileable"), true);

  for (const std::string& suffix : {std::string("_basecolor.png"), std::string("_normal.png"),
                                    std::string("_displacement.exr")}) {
    const DecodedImage tile = decode(sandbox.work() / "tile" / ("marble" + suffix));
    const DecodedImage twice = decode(sandbox.work() / "twice" / ("marble" + suffix));
    const DecodedImage aperiodic = decode(sandbox.work() / "aperiodic" / ("marble" + suffix));
    const float amplitude = *std::max_element(tile.values.begin(), tile.values.end());
    // 8-bit files: one step of rounding; the EXR: float rounding of the shifted phase.
    const float tolerance = suffix == "_displacement.exr" ? 1e-4f * amplitude : 1.0f / 255.0f;
    for (const auto& [x, y] :
         {std::pair{0, 0}, std::pair{kSize, 0}, std::pair{0, kSize}, std::pair{kSize, kSize}}) {
      EXPECT_LE(max_difference(testing::crop(twice, x, y, kSize, kSize), tile.values), tolerance)
          << suffix << " copy at " << x << "," << y;
    }
    // The check can tell: without the period the right half is a different texture.
    EXPECT_GT(max_difference(testing::crop(aperiodic, kSize, kSize, kSize, kSize), tile.values),
              10.0f * tolerance)
        << suffix;
  }
}

TEST(CliSolid, PresetSuppliesPatternSeedAndParametersAndSetOverridesThem) {
  Sandbox sandbox;
  sandbox.write_file("p.json",
                     R"({"pattern": "marble", "seed": 11, "parameters": {"turbulence": 2.5,
                         "amplitude": 0.01}})");
  expect_success(sandbox.run("solid --preset p.json --set amplitude=0.02 --size 16 -o out"));
  const nlohmann::json m = read_json(sandbox.work() / "out" / "marble.json");
  EXPECT_EQ(m.at("generator"), "solid:marble");
  EXPECT_EQ(m.at("seed"), 11);
  EXPECT_EQ(m.at("parameters").at("turbulence"), 2.5);
  EXPECT_EQ(m.at("parameters").at("amplitude"), 0.02);
  EXPECT_EQ(m.at("height_encoding").at("amplitude"), 0.02);

  expect_success(sandbox.run("solid marble --preset p.json --seed 12 --size 16 -o out2"));
  EXPECT_EQ(read_json(sandbox.work() / "out2" / "marble.json").at("seed"), 12);
}

TEST(CliSolid, AssignmentValuesAreJsonOrElseText) {
  Sandbox sandbox;
  expect_success(
      sandbox.run("solid marble --size 8 --set 'direction=[0,1,0]' --set amplitude=1e-2 "
                  "-o out"));
  const nlohmann::json parameters = read_json(sandbox.work() / "out" / "marble.json")["parameters"];
  EXPECT_EQ(parameters.at("direction"), (nlohmann::json{0.0, 1.0, 0.0}));
  EXPECT_EQ(parameters.at("amplitude"), 0.01);
}

TEST(CliSolid, RewritingASetLeavesNoTemporaryFiles) {
  Sandbox sandbox;
  expect_success(sandbox.run("solid cells --size 16 -o out"));
  expect_success(sandbox.run("solid cells --size 16 -o out"));
  EXPECT_EQ(sandbox.entries().size(), 6u);  // the folder and its five files
}

}  // namespace
}  // namespace texgen::cli
