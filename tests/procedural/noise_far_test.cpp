// Exact far from the origin: values at 1e9 + small offsets are distinct, smooth (analytic
// gradient matches differences) and continuous across the 32-bit carry of the lattice index.

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "noise_test_support.h"

namespace texgen::procedural {
namespace {

using testing::describe;

TEST(NoiseFar, DistinctValuesAtOneBillionPlusFractions) {
  for (const BasisParams& basis : testing::all_bases()) {
    // Chebyshev F1 can be flat along x (the distance is set by another axis).
    if (basis.kind == Basis::cellular &&
        (basis.feature != CellFeature::f1 || basis.distance == CellDistance::chebyshev)) {
      continue;
    }
    NoiseSpec spec;
    spec.basis = basis;
    spec.fractal.kind = Fractal::none;
    std::set<float> values;
    for (double offset : {0.25, 0.75, 0.125, 0.5, 0.875}) {
      values.insert(evaluate(spec, glm::dvec4(1e9 + offset, 0.3, 0.6, 0.1)).value);
    }
    EXPECT_EQ(values.size(), 5u) << describe(basis);
  }
}

TEST(NoiseFar, SmoothAtOneBillionAndTwoToTheForty) {
  // A float position could not even tell these points apart; the double split keeps the
  // function smooth and its analytic gradient right.
  for (const BasisParams& basis : testing::all_bases()) {
    if (basis.kind == Basis::cellular) continue;  // has edges; covered by the periodic test
    NoiseSpec spec;
    spec.basis = basis;
    spec.fractal.kind = Fractal::none;
    for (double base : {1e9, 1099511627776.0}) {
      int checked = 0;
      for (double offset = 0.05; offset < 1.0; offset += 0.1) {
        const glm::dvec4 p(base + offset, 0.3, 0.6, 0.1);
        const double h = 1e-3;
        glm::dvec4 a = p, b = p;
        a.x -= h;
        b.x += h;
        const double fd = (static_cast<double>(evaluate(spec, b).value) -
                           static_cast<double>(evaluate(spec, a).value)) /
                          (b.x - a.x);  // the step as represented (ulp 2^-12 at 2^40)
        const double g = evaluate(spec, p).gradient.x;
        EXPECT_NEAR(g, fd, 2e-2 * std::max(1.0, std::abs(fd))) << describe(basis) << " at " << base;
        ++checked;
      }
      EXPECT_EQ(checked, 10);
    }
  }
}

TEST(NoiseFar, ContinuousAcrossTheLowWordCarry) {
  // Lattice index 2^32 - 1 has low word 0xFFFFFFFF: key(X + 1) must carry into the high
  // word exactly like key(2^32) computed directly, or the cell edge would jump.
  for (const BasisParams& basis : testing::all_bases()) {
    if (basis.kind == Basis::cellular) continue;
    NoiseSpec spec;
    spec.basis = basis;
    spec.fractal.kind = Fractal::none;
    for (double edge : {4294967296.0, -4294967296.0, 8589934592.0}) {
      for (double y : {0.2, 0.55, 0.9}) {
        const float below = evaluate(spec, glm::dvec4(edge - 1e-6, y, 0.35, 0.7)).value;
        const float above = evaluate(spec, glm::dvec4(edge + 1e-6, y, 0.35, 0.7)).value;
        EXPECT_NEAR(below, above, 1e-4) << describe(basis) << " at " << edge;
      }
    }
  }
}

}  // namespace
}  // namespace texgen::procedural
