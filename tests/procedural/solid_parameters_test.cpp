// make_solid's checks (unknown pattern / key, wrong type, out of range) and what
// solid_patterns() and parameters() document.

#include <set>
#include <string>

#include <gtest/gtest.h>

#include "texgen/core/error.hpp"
#include "texgen/procedural/solid.hpp"

namespace texgen::procedural {
namespace {

using nlohmann::json;

std::string error_of(const std::string& pattern, const json& parameters,
                     const SolidOptions& options = {}) {
  try {
    make_solid(pattern, parameters, options);
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(SolidParametersTest, PatternsAreListedInAStableOrder) {
  std::vector<std::string> names;
  for (const PatternInfo& info : solid_patterns()) names.push_back(info.name);
  EXPECT_EQ(names, (std::vector<std::string>{"marble", "granite", "wood", "cells", "clouds"}));
}

TEST(SolidParametersTest, EveryParameterIsDocumentedWithADefaultInRange) {
  for (const PatternInfo& info : solid_patterns()) {
    EXPECT_FALSE(info.description.empty()) << info.name;
    std::set<std::string> seen;
    for (const ParameterInfo& p : info.parameters) {
      EXPECT_TRUE(seen.insert(p.name).second) << info.name << " declares " << p.name << " twice";
      EXPECT_FALSE(p.description.empty()) << info.name << "." << p.name;
      if (p.default_value.is_number()) {
        EXPECT_LE(p.min, p.default_value.get<double>()) << info.name << "." << p.name;
        EXPECT_GE(p.max, p.default_value.get<double>()) << info.name << "." << p.name;
      }
      if (p.default_value.is_string()) {
        EXPECT_FALSE(p.choices.empty()) << info.name << "." << p.name;
      }
    }
    EXPECT_TRUE(seen.count("amplitude")) << info.name;
    EXPECT_TRUE(seen.count("color_ramp")) << info.name;
  }
}

TEST(SolidParametersTest, DefaultsBuildEveryPattern) {
  for (const PatternInfo& info : solid_patterns()) {
    EXPECT_NO_THROW(make_solid(info.name, json::object(), {})) << info.name;
    EXPECT_NO_THROW(make_solid(info.name, json(), {})) << info.name << " with null parameters";
  }
}

TEST(SolidParametersTest, UnknownPatternListsTheValidOnes) {
  const std::string message = error_of("marbel", json::object());
  EXPECT_TRUE(contains(message, "marbel")) << message;
  EXPECT_TRUE(contains(message, "marble, granite, wood, cells, clouds")) << message;
}

TEST(SolidParametersTest, UnknownKeyListsTheValidKeys) {
  const std::string message = error_of("wood", json{{"ring_frequncy", 3}});
  EXPECT_TRUE(contains(message, "ring_frequncy")) << message;
  EXPECT_TRUE(contains(message, "valid keys")) << message;
  EXPECT_TRUE(contains(message, "ring_frequency")) << message;
  EXPECT_TRUE(contains(message, "color_ramp")) << message;
}

TEST(SolidParametersTest, OutOfRangeStatesTheRange) {
  const std::string message = error_of("marble", json{{"octaves", 30}});
  EXPECT_TRUE(contains(message, "octaves")) << message;
  EXPECT_TRUE(contains(message, "[0, 24]")) << message;
  EXPECT_TRUE(contains(error_of("cells", json{{"jitter", -0.5}}), "[0, 1]"));
  EXPECT_TRUE(contains(error_of("marble", json{{"direction", {1, 2e7, 0}}}), "out of range"));
}

TEST(SolidParametersTest, WrongTypesAreRejected) {
  EXPECT_TRUE(contains(error_of("granite", json{{"frequency", "high"}}), "not a number"));
  EXPECT_TRUE(contains(error_of("granite", json{{"frequency", true}}), "not a number"));
  EXPECT_TRUE(contains(error_of("cells", json{{"feature", 2}}), "not a string"));
  EXPECT_TRUE(contains(error_of("cells", json{{"feature", "f3"}}), "f2_minus_f1, f1, f2"));
  EXPECT_TRUE(contains(error_of("marble", json{{"direction", {1, 0}}}), "[x, y, z]"));
  EXPECT_TRUE(contains(error_of("clouds", json::array()), "JSON object"));
}

TEST(SolidParametersTest, BadRampNamesTheParameterAndTheStop) {
  const std::string message =
      error_of("clouds", json{{"color_ramp", {{{"t", 0.5}, {"color", "#12345"}}}}});
  EXPECT_TRUE(contains(message, "color_ramp")) << message;
  EXPECT_TRUE(contains(message, "stop 0")) << message;
  EXPECT_TRUE(contains(message, "#rrggbb")) << message;
}

TEST(SolidParametersTest, ZeroDirectionsAreRejected) {
  EXPECT_TRUE(contains(error_of("marble", json{{"direction", {0, 0, 0}}}), "non-zero"));
  EXPECT_TRUE(contains(error_of("wood", json{{"axis", {0, 0, 0}}}), "non-zero"));
}

TEST(SolidParametersTest, NegativeTilePeriodIsRejected) {
  SolidOptions options;
  options.tile_period = -1.0;
  EXPECT_TRUE(contains(error_of("granite", json::object(), options), "period"));
}

TEST(SolidParametersTest, ParametersRecordEveryValueTheSeedAndTheGenerator) {
  SolidOptions options;
  options.seed = 0xFFFFFFFFFFFFFFFFull;
  for (const PatternInfo& info : solid_patterns()) {
    const auto field = make_solid(info.name, json::object(), options);
    EXPECT_EQ(field->generator(), "solid:" + info.name);
    const json p = field->parameters();
    for (const ParameterInfo& declared : info.parameters) {
      ASSERT_TRUE(p.contains(declared.name)) << info.name << "." << declared.name;
      EXPECT_EQ(p[declared.name], declared.default_value) << info.name << "." << declared.name;
    }
    EXPECT_EQ(p["seed"].get<std::uint64_t>(), options.seed);
    EXPECT_EQ(p["tile_period"], 0.0);
    EXPECT_TRUE(p["tiling_adjustments"].is_object());
  }
}

TEST(SolidParametersTest, GivenValuesOverrideDefaults) {
  const auto field = make_solid("granite", json{{"octaves", 3.5}, {"amplitude", 0.25}}, {});
  EXPECT_EQ(field->parameters()["octaves"], 3.5);
  EXPECT_FLOAT_EQ(field->height_amplitude(), 0.25f);
}

TEST(SolidParametersTest, MismatchedSpansAreAnError) {
  const auto field = make_solid("clouds", json::object(), {});
  std::vector<core::SurfaceSample> in(3);
  std::vector<core::FieldSample> out(2);
  EXPECT_THROW(field->evaluate(in, out), core::Error);
}

}  // namespace
}  // namespace texgen::procedural
