// Turk's spots on a periodic square against linear theory: the spot count of a hexagonal
// packing of the predicted wavelength (1.155·λ² per spot).

#include <algorithm>
#include <cstdio>

#include <gtest/gtest.h>

#include "texgen/surfaces/reaction_diffusion/grid.hpp"

namespace texgen::surfaces::rd {
namespace {

TEST(RdGridSpots, CountMatchesLinearTheoryOnAPeriodicSquare) {
  const System system = make_system("spots", {{"beta", 12.2}, {"max_time", 100000.0}}, 1);
  const Stability theory = analyse_stability(system.first);
  ASSERT_TRUE(theory.turing_unstable);
  const double predicted = 120.0 * 120.0 / hexagonal_spot_area(theory.wavelength);
  EXPECT_NEAR(predicted, 126.0, 1.0);  // the figure: Turk's system predicts ~126
  const GridPattern grid = grow_on_grid(system, 0, core::Progress::silent());
  const int spots = count_periodic_regions(grid, 0.5f);
  {
    const auto& s = grid.pattern.state;
    auto [a0, a1] = std::minmax_element(s.a.begin(), s.a.end());
    auto [b0, b1] = std::minmax_element(s.b.begin(), s.b.end());
    std::printf("a %g..%g b %g..%g\n", *a0, *a1, *b0, *b1);
    GridPattern inverted = grid;
    for (float& v : inverted.pattern.t) v = 1.0f - v;
    std::printf("low regions %d\n", count_periodic_regions(inverted, 0.5f));
  }
  std::printf("cells %d, spacing %.3f, lambda %.3f, predicted %.1f, measured %d, steps %ld, t %.0f, residual %.2e, %s, %.2f s\n",
              grid.cells, grid.spacing, theory.wavelength, predicted, spots,
              grid.pattern.stages[0].steps, grid.pattern.stages[0].time,
              grid.pattern.stages[0].residual, grid.pattern.stages[0].scheme.c_str(),
              grid.pattern.stages[0].seconds);
  EXPECT_NEAR(spots, predicted, 0.05 * predicted);
}

}  // namespace
}  // namespace texgen::surfaces::rd
