// Parameters varying over the domain: the two ways to write them, both ends range-checked, a
// stable end refused, each source's per-cell values, and the pattern's scale following a
// varying rate as linear theory says (λ ∝ 1/sqrt(s)).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include <OpenImageIO/imagebuf.h>

#include "texgen/core/error.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/surfaces/mesh/generators.hpp"
#include "texgen/surfaces/reaction_diffusion/grid.hpp"
#include "texgen/surfaces/reaction_diffusion/mesh.hpp"
#include "texgen/surfaces/reaction_diffusion/stability.hpp"
#include "texgen/surfaces/reaction_diffusion/variation.hpp"

namespace texgen::surfaces::rd {
namespace {

TEST(RdVariation, ObjectAndShortFormsSayTheSame) {
  ParameterVariation object, text;
  ASSERT_TRUE(parse_variation(
      "beta", {{"from", "height"}, {"axis", "x"}, {"low", 12.1}, {"high", 12.4}}, object));
  ASSERT_TRUE(parse_variation("beta", "12.1..12.4@height:x", text));
  EXPECT_EQ(object.to_json(), text.to_json());
  EXPECT_EQ(text.axis, 0);
  EXPECT_DOUBLE_EQ(text.low, 12.1);
  EXPECT_DOUBLE_EQ(text.high, 12.4);
  ParameterVariation plain;
  EXPECT_FALSE(parse_variation("beta", 12.2, plain));  // a number does not vary
}

TEST(RdVariation, MalformedVariationsAreRefused) {
  ParameterVariation v;
  EXPECT_THROW(parse_variation("beta", "12.1..12.4@colour", v), core::Error);    // no such source
  EXPECT_THROW(parse_variation("beta", "12.1..12.4@height:w", v), core::Error);  // no such axis
  EXPECT_THROW(parse_variation("beta", "12.1..x@height", v), core::Error);
  EXPECT_THROW(parse_variation("beta", "12.1..12.4@map:/no/such.png", v), core::Error);
  EXPECT_THROW(parse_variation("beta", {{"from", "height"}, {"low", 1}}, v), core::Error);
  EXPECT_THROW(parse_variation("domain", "10..20@height", v), core::Error);  // cannot vary
}

TEST(RdVariation, BothEndsAreRangeChecked) {
  EXPECT_THROW(make_system("spots", {{"beta", "12.1..17@height"}}, 0), core::Error);
  EXPECT_THROW(make_system("spots", {{"rate", "-1..0.02@height"}}, 0), core::Error);
  const System ok = make_system("spots", {{"beta", "12.1..12.4@height"}}, 0);
  ASSERT_EQ(ok.variations.size(), 1u);
  EXPECT_DOUBLE_EQ(ok.first.beta, 12.1);
  EXPECT_EQ(ok.parameters["beta"]["from"], "height");
}

TEST(RdVariation, AnEndWithoutTuringInstabilityIsRefusedByName) {
  // β = 11.5 is below Turk's threshold (12): no pattern would grow at that end.
  const System system = make_system("spots", {{"beta", "11.5..12.4@height"}}, 0);
  try {
    resolution_wavelength(system);
    FAIL() << "expected a refusal";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("beta = 11.5"), std::string::npos) << e.what();
  }
}

TEST(RdVariation, CurvatureIsOnlyOnMeshesAndFollowsTheTorus) {
  ParameterVariation v;
  ASSERT_TRUE(parse_variation("rate", "0.01..0.02@curvature", v));
  std::vector<Eigen::Vector3d> positions{{0, 0, 0}, {1, 0, 0}};
  EXPECT_THROW(variation_weights(v, {&positions, {}, 10.0}), core::Error);
  // A torus (R = 1, r = 0.25): |H| = (R + 2r cos v) / (2r (R + r cos v)) is largest on the
  // outer equator (2.4) and smallest on the inner one (1.33).
  const SurfaceMesh torus = build_surface_mesh(make_torus(48, 24));
  positions.clear();
  std::vector<double> h;
  for (const auto vh : torus.mesh.vertices()) {
    const auto& p = torus.mesh.point(vh);
    positions.emplace_back(p[0], p[1], p[2]);
    const double radial = std::hypot(p[0], p[1]);
    const double cos_v = (radial - 1.0) / 0.25;
    h.push_back((1.0 + 0.5 * cos_v) / (0.5 * (1.0 + 0.25 * cos_v)));
  }
  // The mesh's own estimate (cotan Laplacian of the positions) is the analytic |H|.
  const std::vector<double> estimated = mean_curvature_magnitude(torus.mesh);
  double worst = 0.0;
  for (std::size_t i = 0; i < h.size(); ++i)
    worst = std::max(worst, std::abs(estimated[i] - h[i]) / h[i]);
  EXPECT_LT(worst, 0.05);
  const std::vector<double> w = variation_weights(v, {&positions, h, 0.0});
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double radial = std::hypot(positions[i].x(), positions[i].y());
    if (radial > 1.245) {
      EXPECT_DOUBLE_EQ(w[i], 1.0) << "outer equator";
    }
    if (radial < 0.755) {
      EXPECT_DOUBLE_EQ(w[i], 0.0) << "inner equator";
    }
  }
}

TEST(RdVariation, AMapCoversTheTileOrIsProjectedOverTheMesh) {
  // Left half black, right half white; the weights follow x on the tile and on a mesh
  // projected along z.
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("rd_variation_map_" + std::to_string(getpid()) + ".png");
  OIIO::ImageBuf image(OIIO::ImageSpec(16, 16, 1, OIIO::TypeDesc::UINT8));
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const float value = x < 8 ? 0.0f : 1.0f;
      image.setpixel(x, y, &value, 1);
    }
  ASSERT_TRUE(image.write(file.string()));
  ParameterVariation v;
  ASSERT_TRUE(parse_variation("rate", "0.01..0.02@map:" + file.string(), v));
  const std::vector<Eigen::Vector3d> cells{{2.0, 5.0, 0.0}, {8.0, 1.0, 0.0}};
  const std::vector<double> tile = variation_weights(v, {&cells, {}, 10.0});
  EXPECT_NEAR(tile[0], 0.0, 1e-9);
  EXPECT_NEAR(tile[1], 1.0, 1e-9);
  const std::vector<Eigen::Vector3d> mesh{{-3.0, 0.0, 1.0}, {-2.0, 4.0, 0.0}, {3.0, 2.0, 5.0}};
  const std::vector<double> projected = variation_weights(v, {&mesh, {}, 0.0});
  EXPECT_NEAR(projected[0], 0.0, 1e-9);
  EXPECT_NEAR(projected[2], 1.0, 1e-9);
  std::filesystem::remove(file);
}

/// 2π / k over the rows [y0, y1) of a periodic grid pattern, k² = Σ|∇t|² / Σ(t - mean)²
/// (central differences): the local scale, compared between bands.
double band_wavelength(const GridPattern& grid, double y0, double y1) {
  const int n = grid.cells;
  const auto& t = grid.pattern.t;
  auto at = [&](int i, int j) {
    return static_cast<double>(t[static_cast<std::size_t>(((j + n) % n) * n + (i + n) % n)]);
  };
  const int j0 = static_cast<int>(y0 * n), j1 = static_cast<int>(y1 * n);
  double mean = 0.0, count = 0.0;
  for (int j = j0; j < j1; ++j)
    for (int i = 0; i < n; ++i) mean += at(i, j), count += 1.0;
  mean /= count;
  double gradient = 0.0, variance = 0.0;
  for (int j = j0; j < j1; ++j) {
    for (int i = 0; i < n; ++i) {
      const double gx = (at(i + 1, j) - at(i - 1, j)) / (2.0 * grid.spacing);
      const double gy = (at(i, j + 1) - at(i, j - 1)) / (2.0 * grid.spacing);
      gradient += gx * gx + gy * gy;
      variance += (at(i, j) - mean) * (at(i, j) - mean);
    }
  }
  return 2.0 * std::numbers::pi / std::sqrt(gradient / variance);
}

TEST(RdVariation, SpotsShrinkWhereTheRateRisesAsLinearTheorySays) {
  // Turk's rate from 0.025 at the bottom of the tile to 0.1 at the top: λ ∝ 1/sqrt(s).
  const System system =
      make_system("spots", {{"domain", 70.0}, {"rate", "0.025..0.1@height:y"}}, 2);
  const GridPattern grid = grow_on_grid(system, 0, core::Progress::silent());
  EXPECT_EQ(grid.pattern.stages.at(0).kernel, "csr-varying");
  const auto [shortest, longest] = grid.pattern.wavelength_range;
  EXPECT_NEAR(longest / shortest, 2.0, 1e-6);  // sqrt(0.1 / 0.025)
  // Bands away from the tile's wrap (where the rate jumps back): y in [0.1, 0.3] and
  // [0.6, 0.8]; their mean rates give the predicted ratio.
  auto predicted = [&](double y) {
    Reaction r = system.first;
    r.rate = 0.025 + 0.075 * y;
    return analyse_stability(r).wavelength;
  };
  const double measured = band_wavelength(grid, 0.1, 0.3) / band_wavelength(grid, 0.6, 0.8);
  const double expected = predicted(0.2) / predicted(0.7);
  RecordProperty("measured_ratio", std::to_string(measured));
  RecordProperty("predicted_ratio", std::to_string(expected));
  EXPECT_NEAR(measured / expected, 1.0, 0.15) << measured << " vs " << expected;
}

}  // namespace
}  // namespace texgen::surfaces::rd
