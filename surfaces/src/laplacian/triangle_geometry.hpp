#pragma once
// Triangle quantities from the three edge lengths only (so the mesh and its intrinsic
// triangulation share them): area (Heron), corner cotangents (law of cosines), degeneracy,
// mixed-Voronoi vertex areas. Corner i is opposite edge length l[i].

#include <algorithm>
#include <array>
#include <cmath>

namespace texgen::surfaces::laplacian_detail {

/// Faces whose area is at most this times their longest edge squared are degenerate.
inline constexpr double kDegenerateRelativeArea = 1e-12;

/// Relative tolerance for calling a weight negative (see weight_is_negative()).
inline constexpr double kNegativeWeightTolerance = 1e-12;

/// Heron's formula in its stable form (Kahan): lengths sorted a >= b >= c. 0 when the
/// lengths violate the triangle inequality; NaN stays NaN (is_degenerate() catches it).
inline double triangle_area(const std::array<double, 3>& l) {
  std::array<double, 3> s = l;
  std::sort(s.begin(), s.end(), [](double x, double y) { return x > y; });
  const double a = s[0], b = s[1], c = s[2];
  const double p = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  if (std::isnan(p)) return p;
  return p > 0.0 ? 0.25 * std::sqrt(p) : 0.0;
}

/// True when `area` is not finite or at most kDegenerateRelativeArea · longest².
inline bool is_degenerate(double area, const std::array<double, 3>& l) {
  const double longest = std::max({l[0], l[1], l[2]});
  return !std::isfinite(area) || !std::isfinite(longest) ||
         !(area > kDegenerateRelativeArea * longest * longest);
}

/// cot of the corner opposite each edge: (l_j² + l_k² - l_i²) / (4 area); area > 0.
inline std::array<double, 3> corner_cotangents(const std::array<double, 3>& l, double area) {
  const double a2 = l[0] * l[0], b2 = l[1] * l[1], c2 = l[2] * l[2];
  const double inv = 1.0 / (4.0 * area);
  return {(b2 + c2 - a2) * inv, (c2 + a2 - b2) * inv, (a2 + b2 - c2) * inv};
}

/// Meyer et al. 2003 mixed areas of the three corners: Voronoi areas
/// (l_j² cot_j + l_k² cot_k) / 8 when no angle is obtuse; otherwise area/2 to the obtuse
/// corner and area/4 to the others. They sum to `area`.
inline std::array<double, 3> mixed_voronoi_areas(const std::array<double, 3>& l,
                                                 const std::array<double, 3>& cot, double area) {
  for (int i = 0; i < 3; ++i) {
    if (cot[i] < 0.0) {
      std::array<double, 3> m{0.25 * area, 0.25 * area, 0.25 * area};
      m[i] = 0.5 * area;
      return m;
    }
  }
  std::array<double, 3> m{};
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    m[i] = (l[j] * l[j] * cot[j] + l[k] * l[k] * cot[k]) / 8.0;
  }
  return m;
}

/// A weight is negative beyond rounding when w < -tolerance · scale, `scale` being the sum
/// of its faces' weight scales (half the sum of the face's |diagonal| entries, >= √3/2 for
/// the cotan operator), so cocircular edges (w = 0 up to rounding) are not flipped back and
/// forth.
inline bool weight_is_negative(double weight, double scale) {
  return weight < -kNegativeWeightTolerance * scale;
}

}  // namespace texgen::surfaces::laplacian_detail
