// tile_period: every pattern is exactly periodic in x and y (same bits at p and p + period),
// frequencies are rounded to whole cycles per tile and the rounding is recorded.

#include <cmath>
#include <ostream>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "solid_test_support.h"
#include "texgen/core/error.hpp"
#include "texgen/procedural/solid.hpp"

namespace texgen::procedural {
namespace {

using nlohmann::json;
using testing::same_bits;
using testing::sample_at;

struct TilingCase {
  std::string name;
  std::string pattern;
  json parameters;
  double period;
};

void PrintTo(const TilingCase& c, std::ostream* os) {
  *os << c.name;
}

class SolidTilingTest : public ::testing::TestWithParam<TilingCase> {};

/// Dyadic points (multiples of 1/1024) so that p + period is exact in doubles.
std::vector<glm::dvec3> dyadic_points() {
  std::vector<glm::dvec3> points;
  for (int i = 0; i < 24; ++i) {
    points.emplace_back(((i * 37) % 1024) / 1024.0, ((i * 91 + 5) % 1024) / 1024.0,
                        ((i * 13) % 64) / 1024.0 - 0.03125);
  }
  return points;
}

TEST_P(SolidTilingTest, SameBitsOnePeriodAwayInXAndY) {
  const TilingCase& c = GetParam();
  SolidOptions options;
  options.seed = 11;
  options.tile_period = c.period;
  const auto field = make_solid(c.pattern, c.parameters, options);
  const double t = c.period;
  for (const glm::dvec3& p : dyadic_points()) {
    const core::FieldSample here = sample_at(*field, p, 0.0f);
    for (const glm::dvec3 shift : {glm::dvec3(t, 0, 0), glm::dvec3(0, t, 0),
                                   glm::dvec3(-t, 2 * t, 0), glm::dvec3(3 * t, -t, 0)}) {
      const core::FieldSample there = sample_at(*field, p + shift, 0.0f);
      EXPECT_TRUE(same_bits(here, there))
          << c.pattern << " at (" << p.x << ", " << p.y << ", " << p.z << ") + (" << shift.x << ", "
          << shift.y << "): height " << here.height << " vs " << there.height;
    }
  }
}

TEST_P(SolidTilingTest, PeriodicWithAFootprintToo) {
  const TilingCase& c = GetParam();
  SolidOptions options;
  options.tile_period = c.period;
  const auto field = make_solid(c.pattern, c.parameters, options);
  for (const glm::dvec3& p : dyadic_points()) {
    EXPECT_TRUE(
        same_bits(sample_at(*field, p, 1.0f / 256.0f),
                  sample_at(*field, p + glm::dvec3(c.period, -c.period, 0), 1.0f / 256.0f)));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Patterns, SolidTilingTest,
    ::testing::Values(
        TilingCase{"marble", "marble", json::object(), 1.0},
        TilingCase{"marble_odd_frequencies", "marble",
                   json{{"vein_frequency", 3.3},
                        {"frequency", 2.7},
                        {"lacunarity", 2.2},
                        {"warp_amplitude", 0.05},
                        {"warp_frequency", 1.6}},
                   1.0},
        TilingCase{"granite", "granite", json::object(), 1.0},
        TilingCase{"granite_half", "granite", json::object(), 0.5},
        TilingCase{"wood", "wood", json::object(), 1.0},
        TilingCase{"wood_axis_x", "wood",
                   json{{"axis", {1.0, 0.0, 0.0}}, {"axis_origin", {0.0, 0.25, -0.5}}}, 1.0},
        TilingCase{"wood_period_two", "wood", json::object(), 2.0},
        TilingCase{"cells", "cells", json::object(), 1.0},
        TilingCase{"cells_f1", "cells", json{{"feature", "f1"}, {"frequency", 5.4}}, 1.0},
        TilingCase{"clouds", "clouds", json::object(), 1.0}),
    [](const ::testing::TestParamInfo<TilingCase>& test) { return test.param.name; });

TEST(SolidTilingAdjustmentTest, RoundsFrequenciesToWholeCyclesAndRecordsThem) {
  SolidOptions options;
  options.tile_period = 1.0;
  const auto field = make_solid("granite",
                                json{{"frequency", 3.3},
                                     {"lacunarity", 2.4},
                                     {"warp_amplitude", 0.1},
                                     {"warp_frequency", 0.2}},
                                options);
  const json p = field->parameters();
  EXPECT_EQ(p["frequency"], 3.0);
  EXPECT_EQ(p["lacunarity"], 2.0);
  EXPECT_EQ(p["warp_frequency"], 1.0);  // never rounded to 0 cycles
  EXPECT_EQ(p["tiling_adjustments"]["frequency"]["requested"], 3.3);
  EXPECT_EQ(p["tiling_adjustments"]["frequency"]["effective"], 3.0);
  EXPECT_EQ(p["tiling_adjustments"]["lacunarity"]["requested"], 2.4);
  EXPECT_FALSE(p["tiling_adjustments"].contains("octaves"));
}

TEST(SolidTilingAdjustmentTest, HalfPeriodGivesMultiplesOfTwoCyclesPerUnit) {
  SolidOptions options;
  options.tile_period = 0.5;
  const auto field = make_solid("clouds", json{{"frequency", 5.0}}, options);
  EXPECT_EQ(field->parameters()["frequency"], 6.0);  // 2.5 cycles per tile rounds to 3
}

TEST(SolidTilingAdjustmentTest, AperiodicKeepsRequestedValues) {
  const auto field = make_solid("granite", json{{"frequency", 3.3}, {"lacunarity", 2.4}}, {});
  EXPECT_EQ(field->parameters()["frequency"], 3.3);
  EXPECT_EQ(field->parameters()["lacunarity"], 2.4);
  EXPECT_TRUE(field->parameters()["tiling_adjustments"].empty());
}

TEST(SolidTilingAdjustmentTest, MarbleVeinWaveGetsWholeCyclesAlongXAndY) {
  SolidOptions options;
  options.tile_period = 1.0;
  const auto field =
      make_solid("marble", json{{"vein_frequency", 3.0}, {"direction", {1.0, 0.9, 0.0}}}, options);
  const json p = field->parameters();
  const glm::dvec3 d(p["direction"][0].get<double>(), p["direction"][1].get<double>(),
                     p["direction"][2].get<double>());
  const glm::dvec3 wave = p["vein_frequency"].get<double>() * d;
  // 3 * (0.743, 0.669) = (2.23, 2.01) -> (2, 2).
  EXPECT_NEAR(wave.x, 2.0, 1e-12);
  EXPECT_NEAR(wave.y, 2.0, 1e-12);
  EXPECT_NEAR(wave.z, 0.0, 1e-12);
  EXPECT_TRUE(p["tiling_adjustments"].contains("vein_frequency"));
  EXPECT_TRUE(p["tiling_adjustments"].contains("direction"));
}

TEST(SolidTilingAdjustmentTest, EffectiveParametersNeedNoFurtherAdjustment) {
  SolidOptions options;
  options.tile_period = 1.0;
  options.seed = 5;
  const auto first = make_solid(
      "marble", json{{"vein_frequency", 2.6}, {"direction", {1.0, 0.3, 0.1}}, {"frequency", 1.7}},
      options);
  json effective = first->parameters();
  for (const char* key : {"seed", "tile_period", "tiling_adjustments"}) effective.erase(key);
  const auto second = make_solid("marble", effective, options);
  EXPECT_TRUE(second->parameters()["tiling_adjustments"].empty());
  // The wave vector is rebuilt from its length and direction: equal to rounding error.
  for (const glm::dvec3& p : dyadic_points()) {
    EXPECT_NEAR(sample_at(*first, p).height, sample_at(*second, p).height,
                1e-5f * first->height_amplitude());
  }
}

TEST(SolidTilingAdjustmentTest, WoodNeedsAnAxisAlongXYOrZToTile) {
  SolidOptions options;
  options.tile_period = 1.0;
  try {
    make_solid("wood", json{{"axis", {0.0, 1.0, 1.0}}}, options);
    FAIL() << "a slanted axis cannot tile";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("along x, y or z"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(make_solid("wood", json{{"axis", {0.0, 1.0, 1.0}}}, {}));
  EXPECT_NO_THROW(make_solid("wood", json{{"axis", {0.0, -2.0, 0.0}}}, options));
}

TEST(SolidTilingAdjustmentTest, TiledWoodRingsAreCirclesNearTheAxis) {
  // Periodic chords equal distances near the axis: a ring through a point at radius 0.05 in
  // one direction passes through radius 0.05 in another (no noise to disturb it).
  SolidOptions options;
  options.tile_period = 1.0;
  const auto field = make_solid("wood", json{{"turbulence", 0.0}, {"grain", 0.0}}, options);
  const glm::dvec3 centre(0.5, 0.5, 0.0);
  const double r = 0.05;
  const auto along_x = sample_at(*field, centre + glm::dvec3(r, 0, 0));
  const auto diagonal =
      sample_at(*field, centre + glm::dvec3(r / std::sqrt(2.0), r / std::sqrt(2.0), 0));
  EXPECT_NEAR(along_x.height, diagonal.height, 0.02f * field->height_amplitude());
}

}  // namespace
}  // namespace texgen::procedural
