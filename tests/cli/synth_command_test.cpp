// `texgen synth`: a tileable set with its quality report, and bad input refused in one line
// with nothing written.

#include <cmath>
#include <fstream>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>

#include "cli_test_support.hpp"

namespace texgen::cli::testing {
namespace {

/// Writes a w x h 8-bit image of soft stripes with noise (a stationary texture).
void write_exemplar(const std::filesystem::path& path, int w, int h, int channels = 3) {
  OIIO::ImageBuf image(OIIO::ImageSpec(w, h, channels, OIIO::TypeDesc::UINT8));
  std::uint32_t state = 5;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      state = state * 1664525u + 1013904223u;
      const float noise = static_cast<float>(state >> 8) / 16777216.0f;
      float v[3];
      for (int c = 0; c < 3; ++c)
        v[c] = 0.5f + 0.3f * std::sin(0.7f * static_cast<float>(x + 2 * y + 3 * c)) + 0.15f * noise;
      image.setpixel(x, y, v, channels);
    }
  ASSERT_TRUE(image.write(path.string()));
}

TEST(CliSynth, WritesATileableSetWithItsQualityReport) {
  const Sandbox sandbox;
  write_exemplar(sandbox.work() / "sample.png", 40, 36);
  const RunResult result = sandbox.run("synth sample.png --size 64 --seed 4 -o out");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* file : {"sample_basecolor.png", "sample_height.png", "sample_normal.png",
                           "sample_displacement.exr", "sample.json", "sample_quality.json"}) {
    EXPECT_TRUE(std::filesystem::exists(sandbox.work() / "out" / file)) << file;
  }
  const nlohmann::json manifest = read_json(sandbox.work() / "out" / "sample.json");
  EXPECT_EQ(manifest["generator"], "synthesis");
  EXPECT_EQ(manifest["tileable"], true);
  EXPECT_EQ(manifest["synthesis"]["height_source"], "luminance");
  EXPECT_EQ(manifest["synthesis"]["exemplar_size"], nlohmann::json::array({40, 36}));
  const nlohmann::json quality = read_json(sandbox.work() / "out" / "sample_quality.json");
  EXPECT_EQ(quality, manifest["synthesis"]["quality"]);
  for (const char* key : {"coherence", "completeness", "copy_frac_16", "hist_w1", "spec_dist"})
    EXPECT_TRUE(quality.contains(key)) << key;
  EXPECT_NE(result.out.find("coherence"), std::string::npos);
}

TEST(CliSynth, SameSeedGivesTheSameBytesAtOneAndTwoThreads) {
  const Sandbox sandbox;
  write_exemplar(sandbox.work() / "sample.png", 40, 40);
  ASSERT_EQ(sandbox.run("--quiet --threads 1 synth sample.png --size 64 -o one").exit_code, 0);
  ASSERT_EQ(sandbox.run("--quiet --threads 2 synth sample.png --size 64 -o two").exit_code, 0);
  for (const char* file : {"sample_basecolor.png", "sample_height.png", "sample_normal.png",
                           "sample_displacement.exr"}) {
    EXPECT_EQ(read_text(sandbox.work() / "one" / file), read_text(sandbox.work() / "two" / file))
        << file;
  }
}

TEST(CliSynth, HeightMapBesideTheColourIsTransferredAndRecorded) {
  const Sandbox sandbox;
  write_exemplar(sandbox.work() / "sample.png", 40, 40);
  write_exemplar(sandbox.work() / "height.png", 40, 40, 1);
  const RunResult result =
      sandbox.run("--quiet synth sample.png --height height.png --size 64 -o out");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json manifest = read_json(sandbox.work() / "out" / "sample.json");
  EXPECT_EQ(manifest["synthesis"]["height_source"], "height map");
}

TEST(CliSynth, BadInputIsRefusedInOneLineWithNothingWritten) {
  const Sandbox sandbox;
  write_exemplar(sandbox.work() / "sample.png", 40, 40);
  write_exemplar(sandbox.work() / "tiny.png", 5, 5);
  write_exemplar(sandbox.work() / "other.png", 30, 40, 1);
  { std::ofstream(sandbox.work() / "text.png") << "not an image"; }
  expect_refused(sandbox, "synth no-such-file.png -o out");
  expect_refused(sandbox, "synth text.png -o out");
  EXPECT_NE(expect_refused(sandbox, "synth tiny.png -o out").find("neighbourhood"),
            std::string::npos);
  EXPECT_NE(expect_refused(sandbox, "synth sample.png --height other.png -o out").find("30x40"),
            std::string::npos);
  expect_refused(sandbox, "synth sample.png --size 100000 -o out");
  expect_refused(sandbox, "synth sample.png --set no_such_key=1 -o out");
  expect_refused(sandbox, "synth sample.png --set neighbourhood=6 -o out");
  expect_refused(sandbox, "synth sample.png");
}

const char* kOctahedron =
    "OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
    "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n";

TEST(CliSynth, OnAMeshWritesTheTexturedMeshItsSetAndTheSurfaceReport) {
  const Sandbox sandbox;
  write_exemplar(sandbox.work() / "sample.png", 32, 32);
  sandbox.write_file("octa.off", kOctahedron);
  const RunResult result = sandbox.run(
      "synth sample.png --mesh octa.off --format ply --size 128 --set iterations=2 -o out");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* file : {"octa.ply", "octa_basecolor.png", "octa_height.png", "octa_normal.png",
                           "octa_displacement.exr", "octa.json", "octa_quality.json"}) {
    EXPECT_TRUE(std::filesystem::exists(sandbox.work() / "out" / file)) << file;
  }
  const nlohmann::json manifest = read_json(sandbox.work() / "out" / "octa.json");
  EXPECT_EQ(manifest["generator"], "synthesis:surface");
  EXPECT_EQ(manifest["tileable"], false);
  const nlohmann::json& surface = manifest["synthesis"]["surface"];
  EXPECT_GT(surface["levels"][0]["vertices"].get<int>(), 1000);
  EXPECT_EQ(surface["direction_field"]["index_sum"], 2.0);  // the octahedron is a sphere
  // Default texel size: the exemplar's width spans a third of the largest extent (2 units).
  EXPECT_NEAR(surface["exemplar_span"].get<double>(), 2.0 / 3.0, 1e-9);
  const nlohmann::json quality = read_json(sandbox.work() / "out" / "octa_quality.json");
  EXPECT_EQ(quality["coherent_edges"], surface["coherent_edges"]);
  EXPECT_NE(result.out.find("coherent edges"), std::string::npos);
}

TEST(CliSynth, OnAMeshBadInputIsRefusedInOneLineWithNothingWritten) {
  const Sandbox sandbox;
  write_exemplar(sandbox.work() / "sample.png", 32, 32);
  sandbox.write_file("octa.off", kOctahedron);
  sandbox.write_file("broken.off", "OFF\n6 8 0\n1 0 0\n");
  expect_refused(sandbox, "synth sample.png --mesh no-such.off -o out");
  expect_refused(sandbox, "synth sample.png --mesh broken.off -o out");
  expect_refused(sandbox, "synth sample.png --mesh octa.off --format fbx -o out");
  expect_refused(sandbox, "synth sample.png --mesh octa.off --symmetry 3 -o out");
  expect_refused(sandbox, "synth sample.png --mesh octa.off --mtl maya -o out");
  expect_refused(sandbox, "synth sample.png --mesh octa.off --direction diagonal -o out");
  expect_refused(sandbox, "synth sample.png --mesh octa.off --axis 0,0,0 -o out");
  expect_refused(sandbox, "synth sample.png --mesh octa.off --texel-size -1 -o out");
  EXPECT_NE(expect_refused(sandbox, "synth sample.png --mesh octa.off --texel-size 1e-6 -o out")
                .find("--texel-size"),
            std::string::npos);
}

}  // namespace
}  // namespace texgen::cli::testing
