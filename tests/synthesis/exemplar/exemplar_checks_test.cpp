#include "texgen/synthesis/exemplar/exemplar_checks.hpp"

#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "../synthesis_test_images.hpp"

namespace texgen::synthesis {
namespace {

Exemplar from_function(int w, int h, float (*value)(int, int, int, int)) {
  OIIO::ImageBuf image(OIIO::ImageSpec(w, h, 1, OIIO::TypeDesc::FLOAT));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float v = value(x, y, w, h);
      image.setpixel(x, y, &v, 1);
    }
  return make_exemplar(image, "constructed");
}

bool mentions(const std::vector<std::string>& warnings, const std::string& text) {
  for (const std::string& w : warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

TEST(ExemplarChecks, StationaryTextureRaisesNoWarning) {
  const Exemplar exemplar = testing::blob_exemplar(96, 96);
  EXPECT_TRUE(exemplar_warnings(exemplar, 7).empty());
}

TEST(ExemplarChecks, GradientIsNotStationary) {
  const Exemplar gradient = from_function(
      64, 64, [](int x, int, int w, int) { return static_cast<float>(x) / static_cast<float>(w); });
  const std::vector<std::string> warnings = exemplar_warnings(gradient, 7);
  EXPECT_TRUE(mentions(warnings, "not stationary"));
  EXPECT_TRUE(mentions(warnings, "as large as the exemplar"));
}

TEST(ExemplarChecks, SingleObjectIsNotStationary) {
  const Exemplar disc = from_function(64, 64, [](int x, int y, int w, int h) {
    const float dx = static_cast<float>(x - w / 2), dy = static_cast<float>(y - h / 2);
    return dx * dx + dy * dy < 20.0f * 20.0f ? 0.9f : 0.1f;
  });
  EXPECT_TRUE(mentions(exemplar_warnings(disc, 7), "not stationary"))
      << exemplar_statistics(disc, 7).block_mean_spread;
}

TEST(ExemplarChecks, ExemplarUnderTwoNeighbourhoodsAcrossIsWarnedAbout) {
  const Exemplar small = testing::blob_exemplar(12, 40);
  EXPECT_TRUE(mentions(exemplar_warnings(small, 7), "neighbourhoods across"));
}

TEST(ExemplarChecks, SharedExemplarsRaiseNoStationarityWarning) {
  const std::filesystem::path dir = std::filesystem::path(TEXGEN_SHARED_DATA) / "exemplars";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no shared data at " << dir;
  int seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".png") continue;
    ++seen;
    const Exemplar exemplar = load_exemplar({entry.path(), {}, {}});
    const ExemplarStatistics stats = exemplar_statistics(exemplar, 7);
    EXPECT_LE(stats.block_mean_spread, kNonStationarySpread) << entry.path();
  }
  EXPECT_GT(seen, 0);
}

}  // namespace
}  // namespace texgen::synthesis
