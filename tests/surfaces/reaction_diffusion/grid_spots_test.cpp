// Turk's spots on a periodic square against linear theory: the spot count of a hexagonal
// packing of the predicted wavelength (1.155·λ² per spot), and the tile's exact wrap.

#include <gtest/gtest.h>

#include <vector>

#include "texgen/surfaces/reaction_diffusion/grid.hpp"

namespace texgen::surfaces::rd {
namespace {

TEST(RdGridSpots, CountMatchesLinearTheoryOnAPeriodicSquare) {
  const System system = make_system("spots", {{"beta", 12.2}}, 1);
  const Stability theory = analyse_stability(system.first);
  ASSERT_TRUE(theory.turing_unstable);
  const double predicted = 120.0 * 120.0 / hexagonal_spot_area(theory.wavelength);
  EXPECT_NEAR(predicted, 126.0, 1.0);  // the figure for Turk's system at β = 12.2
  const GridPattern grid = grow_on_grid(system, 0, core::Progress::silent());
  ASSERT_TRUE(grid.pattern.stages.at(0).steady) << grid.pattern.stages[0].residual;
  const int spots = count_periodic_regions(grid, 0.5f);
  RecordProperty("spots", spots);
  EXPECT_NEAR(spots, predicted, 0.05 * predicted);
}

TEST(RdGridSpots, TheTileWrapsExactly) {
  const System system = make_system("spots", {{"domain", 40.0}, {"max_time", 2000.0}}, 3);
  const GridPattern grid = grow_on_grid(system, 0, core::Progress::silent());
  const auto field = make_grid_field(grid, system, 1.0);
  std::vector<core::SurfaceSample> samples(4);
  samples[0].position = {0.0, 0.37, 0.0};
  samples[1].position = {1.0, 0.37, 0.0};
  samples[2].position = {0.61, 0.0, 0.0};
  samples[3].position = {0.61, 1.0, 0.0};
  std::vector<core::FieldSample> out(4);
  field->evaluate(samples, out);
  EXPECT_EQ(out[0].height, out[1].height);
  EXPECT_EQ(out[0].color, out[1].color);
  EXPECT_EQ(out[0].height_gradient, out[1].height_gradient);
  EXPECT_EQ(out[2].height, out[3].height);
  EXPECT_EQ(out[2].height_gradient, out[3].height_gradient);
}

TEST(RdGridSpots, SameSeedSameBitsAtAnyThreadCount) {
  const System system = make_system("spots", {{"domain", 40.0}, {"max_time", 3000.0}}, 9);
  const GridPattern one = grow_on_grid(system, 1, core::Progress::silent());
  const GridPattern two = grow_on_grid(system, 2, core::Progress::silent());
  EXPECT_EQ(one.pattern.state.a, two.pattern.state.a);
  EXPECT_EQ(one.pattern.t, two.pattern.t);
}

}  // namespace
}  // namespace texgen::surfaces::rd
