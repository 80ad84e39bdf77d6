// Gray-Scott's wavelength by a pilot run: it follows the diffusion length exactly as
// dimensional analysis says (λ ∝ sqrt(D) at fixed F and k), it agrees with the pattern grown
// on a larger domain, and rates that grow no pattern are refused with the reason.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "texgen/core/error.hpp"
#include "texgen/surfaces/reaction_diffusion/grid.hpp"
#include "texgen/surfaces/reaction_diffusion/pattern.hpp"
#include "texgen/surfaces/reaction_diffusion/pilot_wavelength.hpp"

namespace texgen::surfaces::rd {
namespace {

Reaction gray_scott(double feed, double kill, double diffusion_scale = 1.0) {
  Reaction r = make_system("gray-scott", {{"feed", feed}, {"kill", kill}}, 0).first;
  r.diffusion_a *= diffusion_scale;
  r.diffusion_b *= diffusion_scale;
  return r;
}

TEST(RdPilotWavelength, ScalesAsTheSquareRootOfTheDiffusivities) {
  // Lengths scale as sqrt(D) when F and k stay: four times D, twice the wavelength.
  for (const auto& [feed, kill] : {std::pair{0.0367, 0.0649}, std::pair{0.029, 0.057}}) {
    const PilotWavelength base = measure_pilot_wavelength(gray_scott(feed, kill));
    const PilotWavelength wide = measure_pilot_wavelength(gray_scott(feed, kill, 4.0));
    ASSERT_TRUE(base.failure.empty()) << base.failure;
    ASSERT_TRUE(wide.failure.empty()) << wide.failure;
    EXPECT_NEAR(wide.wavelength / base.wavelength, 2.0, 0.2) << feed << ", " << kill;
  }
}

/// The wavelength of a periodic grid pattern: domain over the power-weighted mean ring of
/// its spectrum's peak, as the pilot reads it, on a run the pilot did not make.
double grid_peak_wavelength(const GridPattern& grid) {
  const int n = grid.cells;
  std::vector<double> t(grid.pattern.t.begin(), grid.pattern.t.end());
  double mean = 0.0;
  for (double v : t) mean += v;
  mean /= static_cast<double>(t.size());
  // Ring power by a direct DFT on the rings up to n / 4 (the pattern is far coarser).
  std::vector<double> rings(static_cast<std::size_t>(n / 4), 0.0);
  for (int ky = -n / 4; ky < n / 4; ++ky) {
    for (int kx = -n / 4; kx < n / 4; ++kx) {
      const auto ring = static_cast<std::size_t>(std::lround(std::hypot(kx, ky)));
      if (ring == 0 || ring >= rings.size()) continue;
      double re = 0.0, im = 0.0;
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
          const double phase = 2.0 * std::numbers::pi * (kx * i + ky * j) / n;
          const double v = t[static_cast<std::size_t>(j * n + i)] - mean;
          re += v * std::cos(phase), im -= v * std::sin(phase);
        }
      }
      rings[ring] += re * re + im * im;
    }
  }
  std::size_t peak = 1;
  for (std::size_t k = 2; k < rings.size(); ++k) peak = rings[k] > rings[peak] ? k : peak;
  double w = 0.0, moment = 0.0;
  for (std::size_t k = peak - 1; k <= std::min(peak + 1, rings.size() - 1); ++k) {
    w += rings[k];
    moment += static_cast<double>(k) * rings[k];
  }
  return grid.cells * grid.spacing / (moment / w);
}

TEST(RdPilotWavelength, AgreesWithThePatternGrownOnALargerDomain) {
  const System system = make_system("gray-scott", {{"domain", 260.0}, {"max_time", 8000.0}}, 4);
  const GridPattern grid = grow_on_grid(system, 0, core::Progress::silent());
  const double measured = grid_peak_wavelength(grid);
  RecordProperty("pilot", std::to_string(grid.pattern.wavelength));
  RecordProperty("full_run", std::to_string(measured));
  EXPECT_NEAR(measured / grid.pattern.wavelength, 1.0, 0.15);
  EXPECT_TRUE(grid.pattern.to_json().contains("pilot"));
}

TEST(RdPilotWavelength, EveryShippedGrayScottPresetGrowsAPattern) {
  // (F, k) = (0.078, 0.061), once shipped as "worms", grows nothing here: the pilot caught it.
  int presets = 0;
  for (const auto& entry : std::filesystem::directory_iterator(preset_directory())) {
    const procedural::Preset preset = load_preset(entry.path().string());
    if (preset.pattern != "gray-scott") continue;
    ++presets;
    const System system = make_system(preset.pattern, preset.parameters, 0);
    const PilotWavelength pilot = measure_pilot_wavelength(system.first);
    EXPECT_TRUE(pilot.failure.empty()) << entry.path() << ": " << pilot.failure;
  }
  EXPECT_GE(presets, 5);
}

TEST(RdPilotWavelength, RatesThatGrowNoPatternAreRefusedWithTheReason) {
  // A high kill rate removes b faster than the reaction makes it: the seeded squares fade.
  const PilotWavelength none = measure_pilot_wavelength(gray_scott(0.01, 0.09));
  EXPECT_EQ(none.wavelength, 0.0);
  EXPECT_NE(none.failure.find("grow no pattern"), std::string::npos) << none.failure;
  const System system = make_system("gray-scott", {{"feed", 0.01}, {"kill", 0.09}}, 0);
  EXPECT_THROW(predicted_wavelength(system), core::Error);
}

}  // namespace
}  // namespace texgen::surfaces::rd
