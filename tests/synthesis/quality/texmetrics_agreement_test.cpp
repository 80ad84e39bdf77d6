// The quality report against the project's yardstick, texmetrics (shared/tools, outside the
// repository; tests/CMakeLists.txt builds it when present at configure time).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "quality/quality_test_images.hpp"
#include "texgen/synthesis/quality/quality_report.hpp"

namespace texgen::synthesis {
namespace {

#ifdef TEXMETRICS_EXE
std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "texgen_quality_test";
  std::filesystem::create_directories(dir);
  return dir / name;
}

/// An 8-bit image as texmetrics reads it (v = n / 255.0f), from a PNG of the shared data.
OIIO::ImageBuf shared_exemplar(const std::string& name) {
  OIIO::ImageBuf file(std::string(TEXGEN_SHARED_DATA) + "/exemplars/" + name);
  if (!file.read(0, 0, true, OIIO::TypeDesc::FLOAT)) return {};
  const int w = file.spec().width, h = file.spec().height, n = file.spec().nchannels;
  OIIO::ImageBuf image = testing::blank(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float v[3];
      for (int c = 0; c < 3; ++c) {
        const float f = file.getchannel(x, y, 0, n >= 3 ? c : 0);
        v[c] = static_cast<float>(std::lround(f * 255.0f)) / 255.0f;
      }
      testing::set(image, x, y, v);
    }
  }
  return image;
}

std::string fixed(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

nlohmann::json run_texmetrics(const std::filesystem::path& exemplar,
                              const std::filesystem::path& output, int k) {
  const std::string command = std::string("\"") + TEXMETRICS_EXE + "\" \"" + exemplar.string() +
                              "\" \"" + output.string() + "\" " + std::to_string(k);
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {};
  std::string line;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) line += buffer;
  if (pclose(pipe) != 0) return {};
  return nlohmann::json::parse(line, nullptr, false);
}

/// Every figure of measure_quality against texmetrics' printed one: coherence and
/// completeness within 1e-6 (printed to 6 decimals), the copy and usage figures equal at
/// the printed precision, hist_w1 within 1e-5, spec_dist within 1e-4.
void expect_agreement(const OIIO::ImageBuf& exemplar, const OIIO::ImageBuf& output, int k,
                      const std::string& name) {
  const auto ex_path = scratch(name + "_exemplar.ppm"), out_path = scratch(name + "_output.ppm");
  ASSERT_TRUE(testing::write_ppm(exemplar, ex_path));
  ASSERT_TRUE(testing::write_ppm(output, out_path));
  const nlohmann::json t = run_texmetrics(ex_path, out_path, k);
  ASSERT_TRUE(t.is_object()) << "texmetrics failed on " << name;
  QualityOptions options;
  options.patch = k;
  const QualityReport r = measure_quality(exemplar, output, options);
  EXPECT_EQ(t["k"].get<int>(), r.patch) << name;
  EXPECT_NEAR(t["coherence"].get<double>(), r.coherence, 1e-6) << name;
  EXPECT_NEAR(t["completeness"].get<double>(), r.completeness, 1e-6) << name;
  auto printed = [&](const char* key, double mine, int digits) {
    EXPECT_EQ(fixed(t[key].get<double>(), digits), fixed(mine, digits)) << name << " " << key;
  };
  printed("copy_frac_16", r.copy_fraction, 4);
  printed("max_copy", r.max_copy, 4);
  printed("mean_copy_region", r.mean_copy_region, 1);
  printed("usage_entropy", r.usage_entropy, 4);
  printed("unused", r.unused, 4);
  EXPECT_NEAR(t["hist_w1"].get<double>(), r.hist_w1, 1e-5) << name;
  EXPECT_NEAR(t["spec_dist"].get<double>(), r.spectrum_distance, 1e-4) << name;
}
#endif

TEST(TexmetricsAgreement, EveryFigureAgreesOnMosaicsOfSharedExemplars) {
#ifndef TEXMETRICS_EXE
  GTEST_SKIP() << "texmetrics was not built: " << TEXGEN_SOURCE_DIR
               << "/../shared/tools/texmetrics.cpp was absent at configure time";
#else
  const OIIO::ImageBuf pebbles = shared_exemplar("pebbles.png");
  const OIIO::ImageBuf leopard = shared_exemplar("leopard.png");
  const OIIO::ImageBuf dunes = shared_exemplar("dunes.png");  // grey, read into R, G, B
  if (!pebbles.initialized() || !leopard.initialized() || !dunes.initialized()) {
    GTEST_SKIP() << "no shared exemplars at " << TEXGEN_SHARED_DATA << "/exemplars (CI has them)";
  }
  // Randomly placed 12x12 blocks: exact copies inside, seams between.
  const OIIO::ImageBuf pebbles_crop = testing::crop(pebbles, 10, 20, 64, 60);
  expect_agreement(pebbles_crop, testing::mosaic(pebbles_crop, 84, 76, 12, 1), 7, "pebbles");
  // Non-square, 24x24 blocks perturbed by up to 2/255 (copy regions without exact copies,
  // near ties), k = 5.
  expect_agreement(leopard, testing::mosaic(leopard, 70, 78, 24, 2, 2), 5, "leopard");
  // Grey, 30x30 blocks: copy regions of 24x24 >= 256 positions.
  const OIIO::ImageBuf dunes_crop = testing::crop(dunes, 0, 0, 60, 64);
  expect_agreement(dunes_crop, testing::mosaic(dunes_crop, 90, 80, 30, 3), 7, "dunes");
#endif
}

}  // namespace
}  // namespace texgen::synthesis
