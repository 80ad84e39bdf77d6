// Moments of one octave of each basis, measured over 2^18 uniform random points in
// [-1000, 1000]^D (cellular at jitter 1; used as an approximation for other jitters).

#include "noise_moments.h"

#include <array>

namespace texgen::procedural::detail {
namespace {

// [metric][feature] for cellular noise, {mean, mean of |n|, mean of n^2}.
constexpr std::array<std::array<BasisMoments, 3>, 3> kCellular2{{
    {{{0.4296, 0.4296, 0.2204}, {0.6993, 0.6993, 0.5201}, {0.2697, 0.2697, 0.1130}}},
    {{{0.5408, 0.5408, 0.3504}, {0.8770, 0.8770, 0.8191}, {0.3362, 0.3362, 0.1759}}},
    {{{0.3818, 0.3818, 0.1743}, {0.6219, 0.6219, 0.4122}, {0.2401, 0.2401, 0.0899}}},
}};
constexpr std::array<std::array<BasisMoments, 3>, 3> kCellular3{{
    {{{0.5205, 0.5205, 0.3006}, {0.7172, 0.7172, 0.5347}, {0.1967, 0.1967, 0.0636}}},
    {{{0.7648, 0.7648, 0.6503}, {1.0523, 1.0523, 1.1528}, {0.2875, 0.2875, 0.1361}}},
    {{{0.4208, 0.4208, 0.1967}, {0.5793, 0.5793, 0.3493}, {0.1586, 0.1586, 0.0414}}},
}};

}  // namespace

BasisMoments basis_moments(const BasisParams& basis) {
  const bool two = basis.dimensions == 2;
  switch (basis.kind) {
    case Basis::gradient:
      if (two) return {0.0, 0.2558, 0.0987};
      if (basis.dimensions == 3) return {0.0, 0.2201, 0.0729};
      return {0.0, 0.2138, 0.0694};
    case Basis::simplex:
      return two ? BasisMoments{0.0, 0.4738, 0.2986} : BasisMoments{0.0, 0.3109, 0.1510};
    case Basis::value:
      return two ? BasisMoments{0.0, 0.3781, 0.2043} : BasisMoments{0.0, 0.3307, 0.1607};
    case Basis::cellular: {
      const auto& table = two ? kCellular2 : kCellular3;
      return table[static_cast<std::size_t>(basis.distance)]
                  [static_cast<std::size_t>(basis.feature)];
    }
  }
  return {};
}

}  // namespace texgen::procedural::detail
