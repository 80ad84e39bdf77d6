// True periodic variants: value and gradient are bit-equal one period apart on every axis,
// for single octaves, fBm and warps; and the wrap is exact far from the origin.

#include <gtest/gtest.h>

#include <random>

#include "noise_test_support.h"

namespace texgen::procedural {
namespace {

using testing::bits;
using testing::describe;

/// Dyadic points (multiples of 1/64) so p + period is exact in double.
glm::dvec4 dyadic_point(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> u(-640, 640);
  return glm::dvec4(u(rng), u(rng), u(rng), u(rng)) / 64.0;
}

void expect_periodic(const NoiseSpec& spec, const std::string& label) {
  std::mt19937_64 rng(9);
  const int dims = spec.basis.dimensions;
  for (int i = 0; i < 40; ++i) {
    const glm::dvec4 p = dyadic_point(rng);
    const NoiseSample s = evaluate(spec, p);
    for (int a = 0; a < dims; ++a) {
      for (int k : {-2, 1, 3}) {
        glm::dvec4 q = p;
        q[a] += k * spec.basis.period[static_cast<std::size_t>(a)] / spec.fractal.frequency;
        const NoiseSample t = evaluate(spec, q);
        ASSERT_EQ(bits(s.value), bits(t.value)) << label << " axis " << a << " shift " << k;
        for (int b = 0; b < dims; ++b) {
          ASSERT_EQ(bits(s.gradient[b]), bits(t.gradient[b])) << label << " axis " << a;
        }
      }
    }
  }
}

NoiseSpec periodic_spec(const BasisParams& basis) {
  NoiseSpec spec;
  spec.basis = basis;
  spec.basis.period = {3, 5, 4, 2};
  for (int a = basis.dimensions; a < 4; ++a) spec.basis.period[static_cast<std::size_t>(a)] = 0;
  spec.fractal.frequency = 2.0;  // a power of two keeps p * f exact
  return spec;
}

TEST(NoisePeriodic, EveryPeriodicBasisSingleOctave) {
  for (const BasisParams& basis : testing::all_bases()) {
    if (basis.kind == Basis::simplex) continue;  // rejected by validate(), tested there
    NoiseSpec spec = periodic_spec(basis);
    spec.fractal.kind = Fractal::none;
    expect_periodic(spec, describe(basis));
  }
}

TEST(NoisePeriodic, FbmWithIntegerLacunarity) {
  for (const BasisParams& basis : testing::all_bases()) {
    if (basis.kind == Basis::simplex) continue;
    if (basis.kind == Basis::cellular && basis.feature != CellFeature::f1) continue;
    NoiseSpec spec = periodic_spec(basis);
    spec.fractal.octaves = 4.5;
    spec.fractal.lacunarity = 3;
    expect_periodic(spec, describe(basis) + " fbm");
  }
}

TEST(NoisePeriodic, WarpedNoiseStaysPeriodic) {
  BasisParams basis;
  NoiseSpec spec = periodic_spec(basis);
  spec.fractal.kind = Fractal::ridged;
  spec.warp.amplitude = 0.25;  // a power of two keeps p + a W exact
  spec.warp.frequency = 4.0;   // twice the fractal frequency
  spec.warp.octaves = 2;
  expect_periodic(spec, "warped ridged");
}

TEST(NoisePeriodic, DiffersWithinOnePeriod) {
  NoiseSpec spec = periodic_spec(BasisParams{});
  const float a = evaluate(spec, glm::dvec4(0.3, 0.2, 0.1, 0)).value;
  const float b = evaluate(spec, glm::dvec4(0.3 + 0.5, 0.2, 0.1, 0)).value;  // half a period
  EXPECT_NE(a, b);
}

TEST(NoisePeriodic, WrapIsExactFarFromTheOrigin) {
  // With frequency 1 the lattice coordinate is the position itself: at k * P + x (k * P near
  // 1e9 and 2^40) the fraction is exact and the wrapped index hashes like the one at x.
  for (const BasisParams& basis : testing::all_bases()) {
    if (basis.kind == Basis::simplex) continue;
    NoiseSpec spec;
    spec.basis = basis;
    spec.basis.period = {7, 7, 7, 7};
    for (int a = basis.dimensions; a < 4; ++a) spec.basis.period[static_cast<std::size_t>(a)] = 0;
    spec.fractal.kind = Fractal::none;
    for (double far : {7.0 * 142857142.0, 7.0 * 157079632679.0}) {
      for (double x : {0.3, 0.71, 6.9}) {
        const double shifted = far + x;
        const double fraction = shifted - far;  // exact: what the far point really holds
        const NoiseSample near_sample = evaluate(spec, glm::dvec4(fraction, 0.4, 0.6, 0.2));
        const NoiseSample far_sample = evaluate(spec, glm::dvec4(shifted, 0.4, 0.6, 0.2));
        EXPECT_EQ(bits(near_sample.value), bits(far_sample.value)) << describe(basis) << " " << far;
        EXPECT_EQ(bits(near_sample.gradient.x), bits(far_sample.gradient.x)) << describe(basis);
      }
    }
  }
}

}  // namespace
}  // namespace texgen::procedural
