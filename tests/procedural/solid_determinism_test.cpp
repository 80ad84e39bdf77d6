// Same seed, same bits (also across batch splits); a different seed, a different texture.

#include <gtest/gtest.h>

#include "solid_test_support.h"
#include "texgen/procedural/solid.hpp"

namespace texgen::procedural {
namespace {

using nlohmann::json;
using testing::random_positions;
using testing::same_bits;
using testing::samples_at;

class SolidDeterminismTest : public ::testing::TestWithParam<std::string> {};

TEST_P(SolidDeterminismTest, SameSeedGivesSameBits) {
  SolidOptions options;
  options.seed = 42;
  const auto a = make_solid(GetParam(), json::object(), options);
  const auto b = make_solid(GetParam(), json::object(), options);
  const auto points = random_positions(600, -2.0, 2.0);
  const auto first = samples_at(*a, points, 0.001f);
  const auto second = samples_at(*b, points, 0.001f);
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_TRUE(same_bits(first[i], second[i])) << i;
}

TEST_P(SolidDeterminismTest, BatchSplitDoesNotChangeBits) {
  const auto field = make_solid(GetParam(), json::object(), {});
  const auto points = random_positions(700, -1.0, 1.0);  // spans several internal chunks
  const auto whole = samples_at(*field, points);
  for (std::size_t i = 0; i < points.size(); i += 37) {
    EXPECT_TRUE(same_bits(whole[i], testing::sample_at(*field, points[i]))) << i;
  }
}

TEST_P(SolidDeterminismTest, DifferentSeedGivesADifferentTexture) {
  SolidOptions one;
  one.seed = 1;
  SolidOptions two;
  two.seed = 2;
  const auto a = make_solid(GetParam(), json::object(), one);
  const auto b = make_solid(GetParam(), json::object(), two);
  const auto points = random_positions(400, 0.0, 1.0);
  const auto first = samples_at(*a, points);
  const auto second = samples_at(*b, points);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < points.size(); ++i) differing += first[i].height != second[i].height;
  EXPECT_GT(differing, points.size() * 9 / 10);
}

INSTANTIATE_TEST_SUITE_P(Patterns, SolidDeterminismTest,
                         ::testing::Values("marble", "granite", "wood", "cells", "clouds"));

}  // namespace
}  // namespace texgen::procedural
