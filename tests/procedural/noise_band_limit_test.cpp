// Band limiting: octaves fade out by footprint (weight 1 at f w <= 1/4, 0 at f w >= 2),
// the sum keeps its full normalisation, and a zero footprint is the full sum.

#include <gtest/gtest.h>

#include <cmath>

#include "noise_test_support.h"

namespace texgen::procedural {
namespace {

using testing::bits;

TEST(NoiseBandLimit, FootprintRemovesTheHighOctaves) {
  // 4 octaves at 1, 8, 64, 512 (lacunarity 8) with amplitudes 1, .5, .25, .125. w = 1/256
  // gives f w = 2 for the top octave (weight 0) and 1/4 for the one below (weight 1): the
  // result is the 3-octave sum still divided by the 4-octave amplitude sum.
  for (Basis kind : {Basis::gradient, Basis::value, Basis::simplex}) {
    NoiseSpec four;
    four.basis.kind = kind;
    four.fractal.octaves = 4;
    four.fractal.lacunarity = 8;
    NoiseSpec three = four;
    three.fractal.octaves = 3;
    const auto points = testing::random_points(100, -4, 4, 11);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const glm::dvec4 p(points.axis[0][i], points.axis[1][i], points.axis[2][i], 0);
      const NoiseSample limited = evaluate(four, p, 1.0f / 256.0f);
      const NoiseSample reference = evaluate(three, p);
      const float rescale = 1.75f / 1.875f;
      EXPECT_NEAR(limited.value, reference.value * rescale, 1e-6f);
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(limited.gradient[a], reference.gradient[a] * rescale, 1e-5f);
      }
    }
  }
}

TEST(NoiseBandLimit, TransitionIsSmoothAndMonotoneInTheFootprint) {
  NoiseSpec spec;
  spec.fractal.octaves = 1;  // one octave at f = 1: weight(w) = 1 - smoothstep((w - 1/4) / (7/4))
  spec.fractal.kind = Fractal::fbm;
  const glm::dvec4 p(0.31, 0.47, 0.83, 0);
  const float full = evaluate(spec, p).value;
  ASSERT_NE(full, 0.0f);
  float previous = 1.0f;
  for (float w = 0.25f; w <= 2.0f; w += 1.0f / 64.0f) {
    const float ratio = evaluate(spec, p, w).value / full;
    const float s = std::clamp((w - 0.25f) / 1.75f, 0.0f, 1.0f);
    EXPECT_NEAR(ratio, 1.0f - s * s * (3.0f - 2.0f * s), 1e-5f) << "w " << w;
    EXPECT_LE(ratio, previous + 1e-6f);
    previous = ratio;
  }
}

TEST(NoiseBandLimit, HugeFootprintFadesToTheMean) {
  // fBm of gradient noise has mean 0: every octave faded leaves exactly 0 and no gradient.
  NoiseSpec spec;
  spec.fractal.octaves = 8;
  const NoiseSample s = evaluate(spec, glm::dvec4(0.3, 0.2, 0.1, 0), 10.0f);
  EXPECT_EQ(s.value, 0.0f);
  EXPECT_EQ(s.gradient.x, 0.0f);
  // Turbulence fades to its (positive) mean, the same constant everywhere.
  spec.fractal.kind = Fractal::turbulence;
  const float a = evaluate(spec, glm::dvec4(0.3, 0.2, 0.1, 0), 10.0f).value;
  const float b = evaluate(spec, glm::dvec4(5.3, -2.2, 7.1, 0), 10.0f).value;
  EXPECT_EQ(a, b);
  EXPECT_GT(a, 0.1f);
  EXPECT_LT(a, 0.4f);
}

TEST(NoiseBandLimit, ZeroFootprintIsTheFullSum) {
  NoiseSpec spec;
  spec.fractal.octaves = 7.25;
  const auto points = testing::random_points(64, -3, 3, 13);
  auto with_zero = points;
  with_zero.footprint.assign(points.size(), 0.0f);
  const auto full = testing::run_batch(spec, points.batch(), true);
  const auto zero = testing::run_batch(spec, with_zero.batch(), true);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(bits(full.value[i]), bits(zero.value[i]));
    EXPECT_EQ(bits(full.gradient[2][i]), bits(zero.gradient[2][i]));
  }
}

TEST(NoiseBandLimit, MixedFootprintsInOneVectorStayPerPoint) {
  // A lane with a huge footprint next to lanes with none: each lane's result is its own.
  NoiseSpec spec;
  spec.fractal.octaves = 6;
  auto points = testing::random_points(48, -3, 3, 17);
  points.footprint.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) points.footprint[i] = (i % 3 == 0) ? 5.0f : 0.01f;
  const auto r = testing::run_batch(spec, points.batch(), false);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const glm::dvec4 p(points.axis[0][i], points.axis[1][i], points.axis[2][i], 0);
    EXPECT_EQ(bits(r.value[i]), bits(evaluate(spec, p, points.footprint[i]).value));
  }
}

}  // namespace
}  // namespace texgen::procedural
