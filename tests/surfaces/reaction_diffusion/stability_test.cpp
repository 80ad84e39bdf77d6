// Linear stability against hand-derived results for Turk's system, and the conditions that
// refuse a system with no Turing instability.

#include <gtest/gtest.h>

#include <cmath>

#include "texgen/core/error.hpp"
#include "texgen/surfaces/reaction_diffusion/pattern.hpp"
#include "texgen/surfaces/reaction_diffusion/stability.hpp"

namespace texgen::surfaces::rd {
namespace {

TEST(RdStability, TurkSteadyStateAndJacobianAreAnalytic) {
  Reaction r;  // Turk's values
  r.beta = 12.2;
  const Stability s = analyse_stability(r);
  ASSERT_TRUE(s.has_steady_state);
  EXPECT_NEAR(s.b, 16.0 - 12.2, 1e-12);  // ab = 16, ab - b = β
  EXPECT_NEAR(s.a, 16.0 / 3.8, 1e-12);
  EXPECT_NEAR(s.fa, -r.rate * s.b, 1e-9);
  EXPECT_NEAR(s.fb, -r.rate * s.a, 1e-9);
  EXPECT_NEAR(s.ga, r.rate * s.b, 1e-9);
  EXPECT_NEAR(s.gb, r.rate * (s.a - 1.0), 1e-9);
  EXPECT_TRUE(s.stable_without_diffusion);
  ASSERT_TRUE(s.turing_unstable);
  // The growth rate peaks at the reported wavenumber.
  const double k2 = s.wavenumber * s.wavenumber;
  EXPECT_GT(s.growth_rate, growth_rate(s, r, 0.98 * k2));
  EXPECT_GT(s.growth_rate, growth_rate(s, r, 1.02 * k2));
  EXPECT_NEAR(s.wavelength, 9.95, 0.01);
}

TEST(RdStability, WavelengthScalesAsOneOverSqrtRate) {
  Reaction r;
  r.beta = 12.2;
  const double base = analyse_stability(r).wavelength;
  r.rate *= 4.0;
  EXPECT_NEAR(analyse_stability(r).wavelength, base / 2.0, 1e-6 * base);
}

TEST(RdStability, TheTuringThresholdIsRefusedWithTheFailingCondition) {
  const System at_threshold = make_system("spots", {{"beta", 12.0}}, 0);
  try {
    predicted_wavelength(at_threshold);
    FAIL() << "beta = 12 is on the threshold: no wavenumber grows";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("Turing"), std::string::npos) << e.what();
  }
  // Equal diffusion never gives a Turing instability.
  const System equal = make_system("spots", {{"diffusion_a", 0.1}, {"diffusion_b", 0.1}}, 0);
  EXPECT_THROW(predicted_wavelength(equal), core::Error);
}

TEST(RdStability, GrayScottWithoutAHomogeneousPatternStateIsExplained) {
  Reaction r;
  r.model = ReactionModel::gray_scott;
  r.feed = 0.0367;
  r.kill = 0.0649;
  const Stability s = analyse_stability(r);
  EXPECT_FALSE(s.has_steady_state);
  EXPECT_NE(s.failure.find("4(F + k)^2"), std::string::npos) << s.failure;
  // Gray-Scott still gets a wavelength (measured by a pilot run: pilot_wavelength_test).
  EXPECT_GT(predicted_wavelength(make_system("gray-scott", {}, 0)), 0.0);
}

TEST(RdStability, MeinhardtDefaultsAreTuringUnstable) {
  const Stability s = analyse_stability(make_system("stripes", {}, 0).first);
  EXPECT_TRUE(s.turing_unstable) << s.failure;
  EXPECT_GT(s.wavelength, 0.0);
}

TEST(RdStability, DominantSphereDegreeFollowsTheWavenumber) {
  Reaction r;
  r.beta = 12.2;
  const Stability s = analyse_stability(r);
  for (const double radius : {10.0, 25.0, 60.0}) {
    const int l = dominant_sphere_degree(s, r, radius);
    const double l_continuous =
        0.5 * (-1.0 + std::sqrt(1.0 + 4.0 * s.wavenumber * s.wavenumber * radius * radius));
    EXPECT_LE(std::abs(l - l_continuous), 1.0) << radius;
  }
}

}  // namespace
}  // namespace texgen::surfaces::rd
