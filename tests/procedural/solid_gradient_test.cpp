// The analytic height gradient of every pattern agrees with central differences of height,
// where the height is smooth (turbulence's |n| and clamps have kinks: such points are
// recognised by two step sizes disagreeing, and skipped).

#include <cmath>
#include <ostream>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "solid_test_support.h"
#include "texgen/procedural/solid.hpp"

namespace texgen::procedural {
namespace {

using nlohmann::json;
using testing::random_positions;
using testing::sample_at;

struct GradientCase {
  std::string name;
  std::string pattern;
  json parameters;
  double tile_period = 0.0;
};

std::string case_name(const ::testing::TestParamInfo<GradientCase>& info) {
  return info.param.name;
}

void PrintTo(const GradientCase& c, std::ostream* os) {
  *os << c.name;
}

class SolidGradientTest : public ::testing::TestWithParam<GradientCase> {};

/// (height(p + h e_axis) - height(p - h e_axis)) / 2h.
double central_difference(const core::Field& field, const glm::dvec3& p, int axis, double h) {
  glm::dvec3 step{0.0};
  step[axis] = h;
  const auto up = static_cast<double>(sample_at(field, p + step).height);
  const auto down = static_cast<double>(sample_at(field, p - step).height);
  return (up - down) / (2.0 * h);
}

/// Rounding noise of a central difference with step h: heights are floats <= amplitude,
/// computed from float noise.
double rounding_floor(const core::Field& field, double h) {
  return 3e-7 * static_cast<double>(field.height_amplitude()) / h;
}

/// True when the height is smooth along `axis` around p, so a central difference can be
/// trusted: differences at four step sizes agree (a kink between them makes them differ)
/// and the analytic gradient does not jump within ±1e-6 (a kink closer than every step).
bool smooth_along(const core::Field& field, const glm::dvec3& p, int axis, double* difference) {
  const double steps[] = {2e-5, 1e-5, 2.5e-6, 6.25e-7};
  double previous = central_difference(field, p, axis, steps[0]);
  *difference = central_difference(field, p, axis, steps[1]);
  const double scale = std::abs(*difference);
  for (int i = 1; i < 4; ++i) {
    const double d = i == 1 ? *difference : central_difference(field, p, axis, steps[i]);
    if (std::abs(d - previous) > 0.01 * scale + rounding_floor(field, steps[i])) return false;
    previous = d;
  }
  glm::dvec3 near{0.0};
  near[axis] = 1e-6;
  const glm::dvec3 before(sample_at(field, p - near).height_gradient);
  const glm::dvec3 after(sample_at(field, p + near).height_gradient);
  const glm::dvec3 here(sample_at(field, p).height_gradient);
  return glm::length(after - before) <= 0.05 * glm::length(here) + rounding_floor(field, 1e-5);
}

TEST_P(SolidGradientTest, AnalyticGradientMatchesCentralDifferences) {
  const GradientCase& c = GetParam();
  SolidOptions options;
  options.seed = 3;
  options.tile_period = c.tile_period;
  const auto field = make_solid(c.pattern, c.parameters, options);
  ASSERT_TRUE(field->has_analytic_gradient());

  const auto points = random_positions(150, 0.05, 0.95);
  int compared = 0;
  double worst = 0.0;
  for (const glm::dvec3& p : points) {
    glm::dvec3 numeric{0.0};
    bool smooth = true;
    for (int axis = 0; axis < 3 && smooth; ++axis) {
      smooth = smooth_along(*field, p, axis, &numeric[axis]);
    }
    if (!smooth) continue;  // a kink (|noise|, a clamp, a ring wrap) nearby
    ++compared;
    const glm::dvec3 analytic(sample_at(*field, p).height_gradient);
    const double allowed = 0.01 * glm::length(numeric) + rounding_floor(*field, 1e-5);
    const double error = glm::length(analytic - numeric);
    worst = std::max(worst, error / allowed);
    EXPECT_LE(error, allowed) << c.pattern << " at (" << p.x << ", " << p.y << ", " << p.z
                              << "): analytic " << analytic.x << " " << analytic.y << " "
                              << analytic.z << ", differences " << numeric.x << " " << numeric.y
                              << " " << numeric.z;
  }
  // Most points are smooth: a test that skipped everything would prove nothing.
  EXPECT_GE(compared, 100) << "only " << compared << " smooth points";
  RecordProperty("worst_error_over_allowed", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(
    Patterns, SolidGradientTest,
    ::testing::Values(
        GradientCase{"marble", "marble", json::object()},
        GradientCase{"marble_warped", "marble", json{{"warp_amplitude", 0.1}}},
        GradientCase{"marble_tiled", "marble", json::object(), 1.0},
        GradientCase{"granite", "granite", json::object()},
        GradientCase{"wood", "wood", json::object()},
        GradientCase{"wood_slanted_axis", "wood",
                     json{{"axis", {0.3, 1.0, 0.2}}, {"axis_origin", {0.1, 0.0, -0.4}}}},
        GradientCase{"wood_tiled", "wood", json::object(), 1.0},
        GradientCase{"wood_tiled_axis_y", "wood",
                     json{{"axis", {0.0, 1.0, 0.0}}, {"axis_origin", {0.5, 0.0, -0.3}}}, 1.0},
        GradientCase{"cells", "cells", json::object()},
        GradientCase{"cells_f1_unwarped", "cells",
                     json{{"feature", "f1"}, {"warp_amplitude", 0.0}}},
        GradientCase{"clouds", "clouds", json::object()}),
    case_name);

}  // namespace
}  // namespace texgen::procedural
