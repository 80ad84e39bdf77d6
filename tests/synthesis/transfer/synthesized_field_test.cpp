#include "texgen/synthesis/transfer/synthesized_maps.hpp"

#include <cmath>

#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>

#include "../synthesis_test_images.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/tile_domain.hpp"

namespace texgen::synthesis {
namespace {

/// A map that walks the exemplar in a scrambled but valid order.
CoordinateMap scrambled_map(int w, int h, const Exemplar& exemplar) {
  CoordinateMap map{w, h, {}};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      map.texel.push_back({(x * 7 + y * 3) % exemplar.width(), (y * 5 + x) % exemplar.height_px()});
  return map;
}

float srgb_to_linear(float v) {
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

TEST(SynthesizedField, BakeOfTheMapsSizeReturnsTheTransferredTexels) {
  const Exemplar exemplar = testing::blob_exemplar(20, 16);
  const CoordinateMap map = scrambled_map(24, 24, exemplar);
  SynthesizedMaps maps = transfer_maps(exemplar, map);
  const auto field = make_synthesized_field(maps, {1.0 / 24.0, 2.0}, nlohmann::json::object());
  core::TileDomain domain;
  domain.size = 24;
  const core::TextureSet set = core::bake_tile(*field, domain, 1, core::Progress::silent());
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 24; ++x) {
      float expected[3], baked[3];
      exemplar.color.getpixel(map.at(x, y).x, map.at(x, y).y, expected, 3);
      set.basecolor.getpixel(x, y, baked, 3);
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(baked[c], srgb_to_linear(expected[c]), 1e-6f);
    }
}

TEST(SynthesizedField, TransferredNormalsAreTheBakedNormals) {
  Exemplar exemplar = testing::blob_exemplar(20, 16);
  OIIO::ImageBuf normal(OIIO::ImageSpec(20, 16, 3, OIIO::TypeDesc::FLOAT));
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 20; ++x) {
      const float a = 0.3f * static_cast<float>(x), b = 0.2f * static_cast<float>(y);
      float n[3] = {0.4f * std::sin(a), 0.3f * std::cos(b), 1.0f};
      const float length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (float& v : n) v /= length;
      normal.setpixel(x, y, n, 3);
    }
  exemplar.normal = normal;
  const CoordinateMap map = scrambled_map(16, 16, exemplar);
  const auto field = make_synthesized_field(transfer_maps(exemplar, map), {1.0 / 16.0, 2.0},
                                            nlohmann::json::object());
  core::TileDomain domain;
  domain.size = 16;
  const core::TextureSet set = core::bake_tile(*field, domain, 1, core::Progress::silent());
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      float expected[3], baked[3];
      exemplar.normal.getpixel(map.at(x, y).x, map.at(x, y).y, expected, 3);
      set.normal.getpixel(x, y, baked, 3);
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(baked[c], expected[c], 1e-5f) << x << "," << y;
    }
}

TEST(SynthesizedField, CoordinateOutsideTheExemplarIsRefused) {
  const Exemplar exemplar = testing::blob_exemplar(10, 10);
  CoordinateMap map{1, 1, {{10, 0}}};
  EXPECT_THROW(transfer_maps(exemplar, map), core::Error);
}

}  // namespace
}  // namespace texgen::synthesis
