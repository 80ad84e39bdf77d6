// Band limiting: a large footprint filters the pattern, so its height varies less over a
// grid than when point-sampled; footprint 0 keeps every detail.

#include <gtest/gtest.h>

#include "solid_test_support.h"
#include "texgen/procedural/solid.hpp"

namespace texgen::procedural {
namespace {

using nlohmann::json;

double height_variance(const core::Field& field, float footprint) {
  std::vector<glm::dvec3> grid;
  for (int j = 0; j < 64; ++j) {
    for (int i = 0; i < 64; ++i) grid.emplace_back((i + 0.5) / 64.0, (j + 0.5) / 64.0, 0.0);
  }
  const auto samples = testing::samples_at(field, grid, footprint);
  double sum = 0.0, sum_sq = 0.0;
  for (const core::FieldSample& s : samples) {
    const auto h = static_cast<double>(s.height);
    sum += h;
    sum_sq += h * h;
  }
  const double n = static_cast<double>(samples.size());
  return sum_sq / n - (sum / n) * (sum / n);
}

class SolidBandLimitTest : public ::testing::TestWithParam<std::string> {};

TEST_P(SolidBandLimitTest, LargeFootprintGivesASmootherHeight) {
  const auto field = make_solid(GetParam(), json::object(), {});
  const double sharp = height_variance(*field, 0.0f);
  const double blurred = height_variance(*field, 0.25f);
  EXPECT_GT(sharp, 0.0);
  EXPECT_LT(blurred, 0.5 * sharp) << "sharp " << sharp << ", blurred " << blurred;
}

INSTANTIATE_TEST_SUITE_P(Patterns, SolidBandLimitTest,
                         ::testing::Values("marble", "granite", "wood", "cells", "clouds"));

TEST(SolidBandLimitTest, MarbleVeinsFadeToTheRampMeanBeyondNyquist) {
  // Veins at 64 cycles/unit with a footprint of 1/64: far beyond the Nyquist limit.
  const auto field = make_solid("marble", json{{"vein_frequency", 64.0}, {"turbulence", 0.0}}, {});
  const auto a = testing::sample_at(*field, {0.1, 0.2, 0.0}, 1.0f / 64.0f);
  const auto b = testing::sample_at(*field, {0.37, 0.61, 0.0}, 1.0f / 64.0f);
  EXPECT_EQ(a.height, 0.0f);
  EXPECT_EQ(a.color, b.color);
}

}  // namespace
}  // namespace texgen::procedural
