// bake_tile: sample placement, analytic normals, region crops, thread-count independence,
// validation.

#include "texgen/core/tile_domain.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include <glm/geometric.hpp>

#include "test_support.hpp"
#include "texgen/core/error.hpp"

namespace texgen::core {
namespace {

using testing::WaveField;

std::vector<float> pixels(const OIIO::ImageBuf& image) {
  std::vector<float> values(image.spec().image_pixels() *
                            static_cast<std::size_t>(image.nchannels()));
  EXPECT_TRUE(image.get_pixels(image.roi(), OIIO::TypeDesc::FLOAT, values.data()));
  return values;
}

/// Pixels of `image` inside `region` (full-image coordinates = image coordinates here).
std::vector<float> crop(const OIIO::ImageBuf& image, const PixelRegion& region) {
  const OIIO::ROI roi(region.x, region.x + region.width, region.y, region.y + region.height, 0, 1,
                      0, image.nchannels());
  std::vector<float> values(static_cast<std::size_t>(region.width) *
                            static_cast<std::size_t>(region.height) *
                            static_cast<std::size_t>(image.nchannels()));
  EXPECT_TRUE(image.get_pixels(roi, OIIO::TypeDesc::FLOAT, values.data()));
  return values;
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(BakeTile, MapsHaveTheRegionSizeAndChannelCounts) {
  const WaveField field;
  const TextureSet set =
      bake_tile(field, {.size = 32, .region = {3, 4, 10, 7}}, 1, Progress::silent());
  for (const OIIO::ImageBuf* map : {&set.basecolor, &set.height, &set.normal}) {
    EXPECT_EQ(map->spec().width, 10);
    EXPECT_EQ(map->spec().height, 7);
    EXPECT_EQ(map->spec().format, OIIO::TypeDesc::FLOAT);
  }
  EXPECT_EQ(set.basecolor.nchannels(), 3);
  EXPECT_EQ(set.height.nchannels(), 1);
  EXPECT_EQ(set.normal.nchannels(), 3);
  EXPECT_FLOAT_EQ(set.height_amplitude, 0.25f);
}

TEST(BakeTile, PixelCentresMapToPositionsWithVUpwards) {
  const WaveField field(0.3, 0.7);
  constexpr int kSize = 16;
  constexpr double kExtent = 2.5;
  const TextureSet set =
      bake_tile(field, {.size = kSize, .extent = kExtent}, 1, Progress::silent());
  const std::vector<float> height = pixels(set.height);
  for (int j = 0; j < kSize; ++j) {
    for (int i = 0; i < kSize; ++i) {
      const double x = (i + 0.5) / kSize * kExtent;
      const double y = (1.0 - (j + 0.5) / kSize) * kExtent;
      const auto expected = static_cast<float>(WaveField::height_at(0.3, field.k(), x, y));
      ASSERT_EQ(height[static_cast<std::size_t>(j * kSize + i)], expected) << i << "," << j;
    }
  }
}

TEST(BakeTile, NormalMapMatchesTheAnalyticNormal) {
  const WaveField field(0.2, 0.5);
  constexpr int kSize = 24;
  const TextureSet set = bake_tile(field, {.size = kSize}, 2, Progress::silent());
  const std::vector<float> normal = pixels(set.normal);
  for (int j = 0; j < kSize; ++j) {
    for (int i = 0; i < kSize; ++i) {
      const double x = (i + 0.5) / kSize;
      const double y = 1.0 - (j + 0.5) / kSize;
      const glm::dvec3 g = WaveField::gradient_at(0.2, field.k(), x, y);
      const glm::dvec3 expected = glm::normalize(glm::dvec3(-g.x, -g.y, 1.0));
      const std::size_t at = static_cast<std::size_t>(j * kSize + i) * 3;
      for (std::size_t c = 0; c < 3; ++c) {
        ASSERT_NEAR(normal[at + c], expected[static_cast<glm::length_t>(c)], 1e-6)
            << "pixel " << i << "," << j << " component " << c;
      }
    }
  }
}

TEST(BakeTile, NumericGradientFallbackApproximatesTheAnalyticNormal) {
  const WaveField analytic(0.2, 1.0, true);
  const WaveField numeric(0.2, 1.0, false);
  const TileDomain domain{.size = 32};
  const std::vector<float> exact =
      pixels(bake_tile(analytic, domain, 1, Progress::silent()).normal);
  const std::vector<float> approx =
      pixels(bake_tile(numeric, domain, 1, Progress::silent()).normal);
  ASSERT_EQ(exact.size(), approx.size());
  for (std::size_t i = 0; i < exact.size(); ++i) {
    // Central differences over +-half a texel: relative slope error (k h / 2)^2 / 6 ~ 0.2%.
    ASSERT_NEAR(approx[i], exact[i], 5e-3) << i;
  }
}

TEST(BakeTile, RegionEqualsTheSameCropOfTheFullImageBitForBit) {
  const WaveField field(0.25, 0.37);
  const TextureSet full = bake_tile(field, {.size = 64, .extent = 1.7}, 2, Progress::silent());
  for (const PixelRegion region : {PixelRegion{5, 7, 20, 33}, PixelRegion{63, 0, 1, 64},
                                   PixelRegion{0, 63, 64, 1}, PixelRegion{40, 41, 24, 23}}) {
    const TextureSet part =
        bake_tile(field, {.size = 64, .extent = 1.7, .region = region}, 2, Progress::silent());
    EXPECT_TRUE(same_bits(pixels(part.basecolor), crop(full.basecolor, region)));
    EXPECT_TRUE(same_bits(pixels(part.height), crop(full.height, region)));
    EXPECT_TRUE(same_bits(pixels(part.normal), crop(full.normal, region)));
  }
}

TEST(BakeTile, OneAndTwoThreadsGiveIdenticalBits) {
  const WaveField field(0.25, 0.3);
  const TileDomain domain{.size = 96, .extent = 3.0, .z = 0.5};
  const TextureSet one = bake_tile(field, domain, 1, Progress::silent());
  const TextureSet two = bake_tile(field, domain, 2, Progress::silent());
  EXPECT_TRUE(same_bits(pixels(one.basecolor), pixels(two.basecolor)));
  EXPECT_TRUE(same_bits(pixels(one.height), pixels(two.height)));
  EXPECT_TRUE(same_bits(pixels(one.normal), pixels(two.normal)));
}

TEST(BakeTile, ManifestDescribesTheBake) {
  const WaveField field;
  const TextureSet set =
      bake_tile(field, {.size = 20, .extent = 2.0, .region = {1, 2, 3, 4}}, 1, Progress::silent());
  const nlohmann::json& m = set.manifest;
  EXPECT_EQ(m.at("generator"), "test:wave");
  EXPECT_EQ(m.at("parameters"), field.parameters());
  EXPECT_EQ(m.at("size"), 20);
  EXPECT_EQ(m.at("region"), (nlohmann::json{{"x", 1}, {"y", 2}, {"width", 3}, {"height", 4}}));
  EXPECT_EQ(m.at("extent"), 2.0);
  EXPECT_TRUE(m.at("timings_ms").at("bake").is_number());
}

TEST(BakeTile, EmptyRegionMeansTheWholeImage) {
  const TextureSet set = bake_tile(WaveField(), {.size = 12}, 1, Progress::silent());
  EXPECT_EQ(set.manifest.at("region"),
            (nlohmann::json{{"x", 0}, {"y", 0}, {"width", 12}, {"height", 12}}));
}

TEST(BakeTile, RejectsSizesOutsideOneTo32768) {
  const WaveField field;
  for (const int size : {0, -4, 32769}) {
    EXPECT_THROW(bake_tile(field, {.size = size}, 1, Progress::silent()), Error) << size;
  }
}

TEST(BakeTile, RejectsRegionsOutsideTheImage) {
  const WaveField field;
  for (const PixelRegion region :
       {PixelRegion{-1, 0, 4, 4}, PixelRegion{0, 0, 17, 4}, PixelRegion{10, 10, 7, 7},
        PixelRegion{0, 0, 0, 4}, PixelRegion{2, 2, 4, -1}}) {
    EXPECT_THROW(bake_tile(field, {.size = 16, .region = region}, 1, Progress::silent()), Error)
        << region.x << "," << region.y << "," << region.width << "," << region.height;
  }
}

TEST(BakeTile, RejectsNonPositiveExtentAndNegativeThreads) {
  const WaveField field;
  EXPECT_THROW(bake_tile(field, {.size = 8, .extent = 0.0}, 1, Progress::silent()), Error);
  EXPECT_THROW(bake_tile(field, {.size = 8, .extent = -1.0}, 1, Progress::silent()), Error);
  EXPECT_THROW(bake_tile(field, {.size = 8}, -1, Progress::silent()), Error);
}

TEST(BakeTile, AdvancesProgressOncePerRow) {
  Progress progress("test", 9, false);
  (void)bake_tile(WaveField(), {.size = 16, .region = {0, 3, 16, 9}}, 2, progress);
  EXPECT_EQ(progress.done(), 9u);
}

}  // namespace
}  // namespace texgen::core
