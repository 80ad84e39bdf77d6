// The lattice-artefact figures on fields whose answer is known: Gaussian random fields with
// a power-law spectrum (stationary, isotropic: nothing to find, nothing tuned to them), the
// same with a planted spike or axis-aligned streaks (must be found), and a crop that does
// not wrap (the periodic component must remove the border cross the raw periodogram shows).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "texgen/procedural/spectrum.hpp"

namespace texgen::procedural {
namespace {

constexpr std::size_t kSize = 1024;

/// Scales a unit-variance field into 16-bit map values around 0.5 (standard deviation 0.1).
std::vector<float> as_map(std::vector<float> field) {
  for (float& v : field) v = 0.5f + 0.1f * v;
  return field;
}

/// The figures of three fields of `exponent`, each a crop of a field twice the size when
/// `cropped` (so not wrapping), else wrapping.
std::vector<SpectrumFigures> three_fields(double exponent, bool cropped, Edges edges) {
  std::vector<SpectrumFigures> figures;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const std::size_t n = cropped ? 2 * kSize : kSize;
    const std::vector<float> field = power_law_field(n, exponent, seed + 10);
    std::vector<float> map(kSize * kSize);
    for (std::size_t y = 0; y < kSize; ++y) {
      for (std::size_t x = 0; x < kSize; ++x) map[y * kSize + x] = field[y * n + x];
    }
    SpectrumOptions options;
    options.edges = edges;
    figures.push_back(measure_spectrum(as_map(map), kSize, options));
  }
  return figures;
}

TEST(SpectrumTest, GaussianRandomFieldsLookStationaryAndIsotropic) {
  // A ring's bins are (nearly) independent exponentials: its max over its median is about
  // 11 at |k| = 400, and the largest over ~400 rings about 18 (raw) or 16 (tapered: fewer
  // independent bins). The axis bins are ~1600 of them, half independent: the axis ratio
  // of one field scatters by ~0.05 (raw) or ~0.07 (tapered); the mean of three by less.
  for (const double exponent : {2.5, 4.5}) {
    for (const bool cropped : {false, true}) {
      const std::vector<SpectrumFigures> figures = three_fields(exponent, cropped, Edges::taper);
      double mean_axis = 0.0;
      for (const SpectrumFigures& f : figures) {
        SCOPED_TRACE(testing::Message() << "exponent " << exponent << (cropped ? " crop" : "")
                                        << ": peak " << f.peak_ratio << " at " << f.peak_radius
                                        << ", axis " << f.axis_ratio << ", rings " << f.rings);
        EXPECT_GT(f.rings, exponent < 4.0 ? 400 : 200);
        EXPECT_GT(f.peak_ratio, 10.0);
        EXPECT_LT(f.peak_ratio, 30.0);
        EXPECT_NEAR(f.axis_ratio, 1.0, 0.15);
        mean_axis += f.axis_ratio / 3.0;
      }
      EXPECT_NEAR(mean_axis, 1.0, 0.08) << "exponent " << exponent << (cropped ? " crop" : "");
    }
  }
}

TEST(SpectrumTest, TheRawPeriodogramOfAWrappingFieldAgrees) {
  double mean_axis = 0.0;
  for (const SpectrumFigures& f : three_fields(3.0, false, Edges::raw)) {
    EXPECT_GT(f.peak_ratio, 12.0);
    EXPECT_LT(f.peak_ratio, 30.0);
    mean_axis += f.axis_ratio / 3.0;
  }
  EXPECT_NEAR(mean_axis, 1.0, 0.06);
}

TEST(SpectrumTest, TheRawPeriodogramOfAMapThatDoesNotWrapShowsItsBorders) {
  for (const SpectrumFigures& f : three_fields(4.0, true, Edges::raw)) {
    EXPECT_GT(f.axis_ratio, 10.0) << "the border cross";
  }
}

TEST(SpectrumTest, FindsAPlantedSpike) {
  std::vector<float> map = as_map(power_law_field(kSize, 2.5, 3));
  // A faint wave of 37 x 160 cycles per map edge (|k| ~ 164), amplitude 3% of the map's standard
  // deviation.
  for (std::size_t y = 0; y < kSize; ++y) {
    for (std::size_t x = 0; x < kSize; ++x) {
      const double phase = 2.0 * std::numbers::pi *
                           (37.0 * static_cast<double>(x) + 160.0 * static_cast<double>(y)) /
                           static_cast<double>(kSize);
      map[y * kSize + x] += static_cast<float>(0.003 * std::cos(phase));
    }
  }
  const SpectrumFigures f = measure_spectrum(map, kSize);
  EXPECT_GT(f.peak_ratio, 1000.0);
  EXPECT_EQ(f.peak_radius, 164);
  EXPECT_NEAR(f.axis_ratio, 1.0, 0.15);
}

TEST(SpectrumTest, FindsAxisAlignedStreaks) {
  // Add a second field smeared along x (streaks): its power sits near ky = 0.
  std::vector<float> map = as_map(power_law_field(kSize, 2.5, 4));
  const std::vector<float> streaks = power_law_field(kSize, 2.5, 5);
  for (std::size_t y = 0; y < kSize; ++y) {
    float run = 0.0f;
    for (std::size_t x = 0; x < kSize; ++x) {
      run = 0.99f * run + 0.01f * streaks[y * kSize + x];
      map[y * kSize + x] += 0.5f * run;
    }
  }
  EXPECT_GT(measure_spectrum(map, kSize).axis_ratio, 1.25);
}

TEST(SpectrumTest, RejectsMapsThatAreNotPowerOfTwoSquares) {
  const std::vector<float> map(100 * 100, 0.5f);
  EXPECT_THROW(measure_spectrum(map, 100), std::invalid_argument);
  EXPECT_THROW(measure_spectrum(std::vector<float>(1000, 0.5f), 32), std::invalid_argument);
}

TEST(SpectrumTest, FlatMapCountsNoRing) {
  const std::vector<float> map(64 * 64, 0.5f);
  const SpectrumFigures f = measure_spectrum(map, 64);
  EXPECT_EQ(f.rings, 0);
  EXPECT_EQ(f.peak_ratio, 0.0);
}

}  // namespace
}  // namespace texgen::procedural
