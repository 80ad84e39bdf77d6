// ColorRamp: JSON parsing, validation, sorting, linear-RGB interpolation, clamping.

#include "texgen/procedural/color_ramp.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "texgen/core/error.hpp"

namespace texgen::procedural {
namespace {

using nlohmann::json;

std::string error_of(const json& stops) {
  try {
    ColorRamp::from_json(stops, "test ramp");
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

TEST(ColorRampTest, SrgbTransferMatchesTheStandardCurve) {
  EXPECT_EQ(srgb_to_linear(0.0f), 0.0f);
  EXPECT_FLOAT_EQ(srgb_to_linear(1.0f), 1.0f);
  EXPECT_NEAR(srgb_to_linear(0.5f), 0.2140411f, 1e-6f);       // ((0.5 + 0.055) / 1.055)^2.4
  EXPECT_NEAR(srgb_to_linear(0.02f), 0.02f / 12.92f, 1e-9f);  // linear toe
  for (float c : {0.01f, 0.2f, 0.5f, 0.9f})
    EXPECT_NEAR(linear_to_srgb(srgb_to_linear(c)), c, 1e-6f);
}

TEST(ColorRampTest, InterpolatesInLinearRgbBetweenHandComputedStops) {
  const ColorRamp ramp = ColorRamp::from_json(json::parse(R"([
      {"t": 0.0, "color": [0.5, 0.5, 0.5]},
      {"t": 1.0, "color": "#ffffff"}])"));
  const float a = 0.21404114f;  // linear value of sRGB 0.5
  EXPECT_NEAR(ramp.evaluate(0.0f).r, a, 1e-6f);
  EXPECT_NEAR(ramp.evaluate(0.25f).g, a + 0.25f * (1.0f - a), 1e-6f);
  EXPECT_NEAR(ramp.evaluate(0.5f).b, a + 0.5f * (1.0f - a), 1e-6f);
  EXPECT_NEAR(ramp.evaluate(1.0f).r, 1.0f, 1e-6f);
}

TEST(ColorRampTest, ParsesHexChannelsSeparately) {
  const ColorRamp ramp = ColorRamp::from_json(json::parse(R"([{"t": 0.5, "color": "#FF8000"}])"));
  const glm::vec3 c = ramp.evaluate(0.3f);
  EXPECT_FLOAT_EQ(c.r, 1.0f);
  EXPECT_FLOAT_EQ(c.g, srgb_to_linear(128.0f / 255.0f));
  EXPECT_EQ(c.b, 0.0f);
  EXPECT_FLOAT_EQ(ramp.stops()[0].srgb.g, 128.0f / 255.0f);
}

TEST(ColorRampTest, SortsStopsGivenOutOfOrder) {
  const ColorRamp ramp = ColorRamp::from_json(json::parse(R"([
      {"t": 1.0, "color": "#ffffff"}, {"t": 0.0, "color": "#000000"}, {"t": 0.5, "color": "#ff0000"}])"));
  ASSERT_EQ(ramp.stops().size(), 3u);
  EXPECT_EQ(ramp.stops()[0].t, 0.0f);
  EXPECT_EQ(ramp.stops()[1].t, 0.5f);
  EXPECT_EQ(ramp.stops()[2].t, 1.0f);
  EXPECT_NEAR(ramp.evaluate(0.25f).r, 0.5f, 1e-6f);  // black .. red
  EXPECT_NEAR(ramp.evaluate(0.25f).g, 0.0f, 1e-6f);
  EXPECT_NEAR(ramp.evaluate(0.75f).g, 0.5f, 1e-6f);  // red .. white
}

TEST(ColorRampTest, ClampsTOutsideTheUnitIntervalAndNan) {
  const ColorRamp ramp = ColorRamp::from_json(json::parse(R"([
      {"t": 0.2, "color": "#000000"}, {"t": 0.8, "color": "#ffffff"}])"));
  EXPECT_EQ(ramp.evaluate(-3.0f), glm::vec3(0.0f));
  EXPECT_EQ(ramp.evaluate(0.1f), glm::vec3(0.0f));  // before the first stop
  EXPECT_EQ(ramp.evaluate(0.9f), glm::vec3(1.0f));  // after the last stop
  EXPECT_EQ(ramp.evaluate(7.0f), glm::vec3(1.0f));
  EXPECT_EQ(ramp.evaluate(std::numeric_limits<float>::quiet_NaN()), glm::vec3(0.0f));
  EXPECT_NEAR(ramp.evaluate(0.5f).r, 0.5f, 1e-6f);
}

TEST(ColorRampTest, EqualPositionsMakeAHardEdgeWhereTheLaterStopWins) {
  const ColorRamp ramp = ColorRamp::from_json(json::parse(R"([
      {"t": 0.0, "color": "#000000"}, {"t": 0.5, "color": "#000000"},
      {"t": 0.5, "color": "#ffffff"}, {"t": 1.0, "color": "#ffffff"}])"));
  EXPECT_EQ(ramp.evaluate(0.4999f), glm::vec3(0.0f));
  EXPECT_EQ(ramp.evaluate(0.5f), glm::vec3(1.0f));
}

TEST(ColorRampTest, SingleStopIsConstant) {
  const ColorRamp ramp = ColorRamp::from_json(json::parse(R"([{"t": 0.3, "color": [1, 0, 0]}])"));
  EXPECT_EQ(ramp.evaluate(0.0f), glm::vec3(1.0f, 0.0f, 0.0f));
  EXPECT_EQ(ramp.evaluate(1.0f), glm::vec3(1.0f, 0.0f, 0.0f));
}

TEST(ColorRampTest, ToJsonRoundTrips) {
  const ColorRamp ramp = ColorRamp::from_json(json::parse(R"([
      {"t": 0.7, "color": "#336699"}, {"t": 0.1, "color": [0.25, 0.5, 1.0]}])"));
  const ColorRamp again = ColorRamp::from_json(ramp.to_json());
  ASSERT_EQ(again.stops().size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(again.stops()[i].t, ramp.stops()[i].t);
    EXPECT_EQ(again.stops()[i].srgb, ramp.stops()[i].srgb);
    EXPECT_EQ(again.stops()[i].linear, ramp.stops()[i].linear);
  }
}

TEST(ColorRampTest, RejectsBadInputWithTheReason) {
  EXPECT_NE(error_of(json::array()).find("at least one"), std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"t": 0})")).find("array"), std::string::npos);
  EXPECT_NE(error_of(json::parse(R"([{"t": 1.5, "color": "#000000"}])")).find("outside [0, 1]"),
            std::string::npos);
  EXPECT_NE(error_of(json::parse(R"([{"t": -0.1, "color": "#000000"}])")).find("outside [0, 1]"),
            std::string::npos);
  EXPECT_NE(error_of(json::parse(R"([{"t": 0.5, "color": [1.2, 0, 0]}])")).find("outside [0, 1]"),
            std::string::npos);
  EXPECT_NE(error_of(json::parse(R"([{"t": 0.5, "color": "#ff80"}])")).find("#rrggbb"),
            std::string::npos);
  EXPECT_NE(error_of(json::parse(R"([{"t": 0.5, "color": "#gg0000"}])")).find("#rrggbb"),
            std::string::npos);
  EXPECT_NE(error_of(json::parse(R"([{"t": 0.5, "color": [1, 0]}])")).find("[r, g, b]"),
            std::string::npos);
  EXPECT_NE(error_of(json::parse(R"([{"t": 0.5}])")).find("missing"), std::string::npos);
  EXPECT_NE(error_of(json::parse(R"([{"t": "a", "color": "#000000"}])")).find("not a number"),
            std::string::npos);
  EXPECT_NE(error_of(json::parse(R"([{"t": 0, "color": "#000000", "alpha": 1}])")).find("alpha"),
            std::string::npos);
}

TEST(ColorRampTest, ErrorNamesTheOffendingStop) {
  const std::string message =
      error_of(json::parse(R"([{"t": 0, "color": "#000000"}, {"t": 2, "color": "#000000"}])"));
  EXPECT_NE(message.find("test ramp stop 1"), std::string::npos) << message;
}

}  // namespace
}  // namespace texgen::procedural
