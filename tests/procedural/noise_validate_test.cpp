// validate(): every out-of-range parameter is rejected with a message naming it and its range.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "texgen/procedural/noise.hpp"

namespace texgen::procedural {
namespace {

struct BadCase {
  const char* name;
  std::function<void(NoiseSpec&)> break_it;
  const char* parameter;  // must appear in the message
  const char* range;      // must appear in the message
};

TEST(NoiseValidate, DefaultSpecIsValid) {
  EXPECT_NO_THROW(validate(NoiseSpec{}));
}

TEST(NoiseValidate, EveryBadParameterThrowsNamingParameterAndRange) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const BadCase cases[] = {
      {"dimensions 5", [](NoiseSpec& s) { s.basis.dimensions = 5; }, "basis.dimensions",
       "2, 3 or 4"},
      {"dimensions 1", [](NoiseSpec& s) { s.basis.dimensions = 1; }, "basis.dimensions",
       "2, 3 or 4"},
      {"4D simplex",
       [](NoiseSpec& s) {
         s.basis.kind = Basis::simplex;
         s.basis.dimensions = 4;
       },
       "basis.dimensions", "2 or 3"},
      {"octaves -1", [](NoiseSpec& s) { s.fractal.octaves = -1; }, "fractal.octaves", "0..24"},
      {"octaves 30", [](NoiseSpec& s) { s.fractal.octaves = 30; }, "fractal.octaves", "0..24"},
      {"octaves NaN", [nan](NoiseSpec& s) { s.fractal.octaves = nan; }, "fractal.octaves", "0..24"},
      {"lacunarity 1", [](NoiseSpec& s) { s.fractal.lacunarity = 1; }, "fractal.lacunarity",
       "(1, 16]"},
      {"gain 2", [](NoiseSpec& s) { s.fractal.gain = 2; }, "fractal.gain", "0..1"},
      {"gain -0.1", [](NoiseSpec& s) { s.fractal.gain = -0.1; }, "fractal.gain", "0..1"},
      {"frequency 0", [](NoiseSpec& s) { s.fractal.frequency = 0; }, "fractal.frequency", "> 0"},
      {"frequency inf",
       [](NoiseSpec& s) { s.fractal.frequency = std::numeric_limits<double>::infinity(); },
       "fractal.frequency", "> 0"},
      {"top octave frequency overflowing a float",
       [](NoiseSpec& s) {
         s.fractal.frequency = 1e20;
         s.fractal.octaves = 24;
         s.fractal.lacunarity = 16;
       },
       "fractal.frequency", "below 1e30"},
      {"ridge offset 3", [](NoiseSpec& s) { s.fractal.ridge_offset = 3; }, "fractal.ridge_offset",
       "0..2"},
      {"negative period", [](NoiseSpec& s) { s.basis.period[0] = -4; }, "basis.period[0]",
       "0..2^30"},
      {"period beyond dims",
       [](NoiseSpec& s) {
         s.basis.dimensions = 2;
         s.basis.period[2] = 4;
       },
       "basis.period[2]", "beyond basis.dimensions"},
      {"periodic simplex",
       [](NoiseSpec& s) {
         s.basis.kind = Basis::simplex;
         s.basis.period[0] = 8;
       },
       "basis.period[0]", "simplex noise cannot be periodic"},
      {"non-integer lacunarity with period",
       [](NoiseSpec& s) {
         s.basis.period = {8, 8, 8, 0};
         s.fractal.lacunarity = 2.5;
       },
       "fractal.lacunarity", "must be an integer"},
      {"warp frequency breaking the period",
       [](NoiseSpec& s) {
         s.basis.period = {8, 8, 8, 0};
         s.warp.amplitude = 0.1;
         s.warp.frequency = 1.3;
       },
       "warp.frequency", "must be an integer"},
      {"huge period",
       [](NoiseSpec& s) {
         s.basis.period[0] = 1 << 30;
         s.fractal.octaves = 24;
       },
       "basis.period", "2^51"},
      {"jitter 1.5",
       [](NoiseSpec& s) {
         s.basis.kind = Basis::cellular;
         s.basis.jitter = 1.5f;
       },
       "basis.jitter", "0..1"},
      {"negative warp amplitude", [](NoiseSpec& s) { s.warp.amplitude = -1; }, "warp.amplitude",
       ">= 0"},
      {"warp frequency 0", [](NoiseSpec& s) { s.warp.frequency = 0; }, "warp.frequency", "> 0"},
      {"warp octaves 25", [](NoiseSpec& s) { s.warp.octaves = 25; }, "warp.octaves", "0..24"},
  };
  for (const BadCase& c : cases) {
    NoiseSpec spec;
    c.break_it(spec);
    try {
      validate(spec);
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const std::invalid_argument& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(c.parameter), std::string::npos) << c.name << ": " << message;
      EXPECT_NE(message.find(c.range), std::string::npos) << c.name << ": " << message;
    }
  }
}

TEST(NoiseValidate, EvaluateValidatesToo) {
  NoiseSpec spec;
  spec.fractal.gain = 2;
  EXPECT_THROW(evaluate(spec, glm::dvec4(0.0)), std::invalid_argument);
  double x = 0;
  PointBatch points;
  points.count = 1;
  points.x = points.y = points.z = &x;
  float v = 0;
  SampleBatch out;
  out.value = &v;
  EXPECT_THROW(evaluate(spec, points, out), std::invalid_argument);
}

TEST(NoiseValidate, BatchWithMissingAxisThrows) {
  NoiseSpec spec;  // 3D
  double x = 0;
  PointBatch points;
  points.count = 1;
  points.x = points.y = &x;
  float v = 0;
  SampleBatch out;
  out.value = &v;
  EXPECT_THROW(evaluate(spec, points, out), std::invalid_argument);
}

TEST(NoiseValidate, NonFiniteInputGivesNaNWithoutCrashing) {
  NoiseSpec spec;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(std::isnan(evaluate(spec, glm::dvec4(nan, 0.5, 0.5, 0)).value));
  EXPECT_TRUE(std::isnan(evaluate(spec, glm::dvec4(inf, 0.5, 0.5, 0)).value));
}

}  // namespace
}  // namespace texgen::procedural
