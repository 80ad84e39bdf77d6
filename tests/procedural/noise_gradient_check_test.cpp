// Analytic gradients against double-precision central differences, for every basis,
// dimension, fractal kind and with domain warp.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "noise_test_support.h"

namespace texgen::procedural {
namespace {

using testing::all_bases;
using testing::describe;

double value_at(const NoiseSpec& spec, glm::dvec4 p, int axis, double offset) {
  p[axis] += offset;
  return static_cast<double>(evaluate(spec, p).value);
}

/// 4th-order central difference of the noise along `axis` at p with step h.
double central_difference(const NoiseSpec& spec, glm::dvec4 p, int axis, double h) {
  return (value_at(spec, p, axis, -2 * h) - 8 * value_at(spec, p, axis, -h) +
          8 * value_at(spec, p, axis, h) - value_at(spec, p, axis, 2 * h)) /
         (12 * h);
}

/// True when the analytic gradient component varies smoothly over the stencil p +- 2h: its
/// increments between the 5 stencil points change by little. A kink of the noise (Voronoi
/// edge, |n| at 0) inside the stencil makes one increment jump.
bool gradient_is_continuous(const NoiseSpec& spec, glm::dvec4 p, int axis, double h, double scale) {
  double g[5];
  for (int k = -2; k <= 2; ++k) {
    glm::dvec4 q = p;
    q[axis] += k * h;
    g[k + 2] = evaluate(spec, q).gradient[axis];
  }
  for (int k = 0; k < 3; ++k) {
    const double second_difference = (g[k + 2] - g[k + 1]) - (g[k + 1] - g[k]);
    if (std::abs(second_difference) > 5e-3 * scale) return false;
  }
  return true;
}

/// True when the stencil around p (reach `reach` position units) touches a lattice cell edge
/// of any octave: there the quintic fade's third derivative jumps and central differences
/// lose their accuracy. Only meaningful without warp.
bool near_cell_edge(const NoiseSpec& spec, const glm::dvec4& p, double reach) {
  if (spec.basis.kind != Basis::gradient && spec.basis.kind != Basis::value) return false;
  const int octaves =
      spec.fractal.kind == Fractal::none ? 1 : static_cast<int>(std::ceil(spec.fractal.octaves));
  double f = spec.fractal.frequency;
  for (int k = 0; k < octaves; ++k, f *= spec.fractal.lacunarity) {
    for (int a = 0; a < spec.basis.dimensions; ++a) {
      const double q = p[a] * f;
      const double distance = std::abs(q - std::round(q));
      if (distance < reach * f) return true;
    }
  }
  return false;
}

/// Checks the gradient at random points against central differences. Points with a kink
/// within the stencil are skipped (the gradient jumps there), and so are points next
/// to a cell edge; at least `min_smooth_fraction` of the points must remain. Every remaining
/// point must agree to 1e-3 relative, except that with warp (whose cell edges are not
/// visible from outside) up to 5% may miss by up to 1e-2.
void check_gradients(const NoiseSpec& spec, const std::string& label, int points = 120,
                     double min_smooth_fraction = 0.8) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  const int dims = spec.basis.dimensions;
  // Large enough that float rounding inside the noise (a few ulp) stays below the tolerance.
  const double h = 1e-3;
  const bool warped = spec.warp.amplitude > 0.0;
  int smooth = 0;
  int loose = 0;
  for (int i = 0; i < points; ++i) {
    const glm::dvec4 p(u(rng), u(rng), u(rng), u(rng));
    if (!warped && near_cell_edge(spec, p, 2.2 * h)) continue;
    const NoiseSample s = evaluate(spec, p);
    double fd[4] = {0, 0, 0, 0};
    bool is_smooth = true;
    double scale = 0;
    for (int a = 0; a < dims; ++a) {
      fd[a] = central_difference(spec, p, a, h);
      is_smooth =
          is_smooth && gradient_is_continuous(spec, p, a, h, std::max(1.0, std::abs(fd[a])));
      scale += fd[a] * fd[a];
    }
    if (!is_smooth) continue;
    ++smooth;
    scale = std::max(1.0, std::sqrt(scale));
    bool missed = false;
    for (int a = 0; a < dims; ++a) {
      const double error = std::abs(static_cast<double>(s.gradient[a]) - fd[a]);
      if (warped && error >= 1e-3 * scale) {
        missed = true;
        EXPECT_LT(error, 1e-2 * scale) << label << " axis " << a;
        continue;
      }
      EXPECT_LT(error, 1e-3 * scale)
          << label << " axis " << a << " at (" << p.x << ", " << p.y << ", " << p.z << ", " << p.w
          << "): analytic " << s.gradient[a] << " vs difference " << fd[a];
    }
    loose += missed ? 1 : 0;
    for (int a = dims; a < 4; ++a) EXPECT_EQ(s.gradient[a], 0.0f) << label;
  }
  EXPECT_LE(loose, smooth / 20) << label << ": too many points off by more than 1e-3";
  EXPECT_GE(smooth, static_cast<int>(points * min_smooth_fraction))
      << label << ": too few smooth points to judge";
}

TEST(NoiseGradientCheck, EveryBasisSingleOctave) {
  for (const BasisParams& basis : all_bases()) {
    NoiseSpec spec;
    spec.basis = basis;
    spec.fractal.kind = Fractal::none;
    spec.fractal.frequency = 1.37;
    check_gradients(spec, describe(basis));
  }
}

TEST(NoiseGradientCheck, EveryFractalKindOnEveryBasis) {
  for (const BasisParams& basis : all_bases()) {
    if (basis.kind == Basis::cellular && basis.feature != CellFeature::f1) continue;
    for (Fractal kind : {Fractal::fbm, Fractal::turbulence, Fractal::ridged}) {
      NoiseSpec spec;
      spec.basis = basis;
      spec.fractal.kind = kind;
      spec.fractal.octaves = 3.5;  // fractional last octave
      spec.fractal.frequency = 0.9;
      spec.fractal.lacunarity = 1.9;
      spec.fractal.ridge_offset = 0.9;
      // Sums of cellular octaves have many edges; |n| and ridges add kinks at n = 0.
      const double min_smooth = basis.kind == Basis::cellular ? 0.5 : 0.65;
      check_gradients(spec, describe(basis) + " fractal " + std::to_string(static_cast<int>(kind)),
                      40, min_smooth);
    }
  }
}

TEST(NoiseGradientCheck, DomainWarpUsesTheJacobian) {
  for (const BasisParams& basis : all_bases()) {
    if (basis.kind == Basis::cellular && basis.feature != CellFeature::f1) continue;
    NoiseSpec spec;
    spec.basis = basis;
    spec.fractal.octaves = 2;
    spec.warp.amplitude = 0.4;
    spec.warp.frequency = 0.7;
    spec.warp.octaves = 2;
    check_gradients(spec, describe(basis) + " warped", 40,
                    basis.kind == Basis::cellular ? 0.5 : 0.8);
  }
}

TEST(NoiseGradientCheck, BatchGradientEqualsSinglePointGradient) {
  NoiseSpec spec;
  spec.warp.amplitude = 0.3;
  const auto points = testing::random_points(37, -5, 5, 3);
  const auto r = testing::run_batch(spec, points.batch(), true);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const NoiseSample s = evaluate(spec, glm::dvec4(points.axis[0][i], points.axis[1][i],
                                                    points.axis[2][i], points.axis[3][i]));
    EXPECT_EQ(testing::bits(s.value), testing::bits(r.value[i]));
    for (int a = 0; a < 3; ++a)
      EXPECT_EQ(testing::bits(s.gradient[a]), testing::bits(r.gradient[a][i]));
    EXPECT_EQ(r.gradient[3][i], 0.0f);
  }
}

}  // namespace
}  // namespace texgen::procedural
