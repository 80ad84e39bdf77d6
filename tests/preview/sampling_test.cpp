// Stratified pixel samples cover every cell of an exact grid once, for any sample count, and
// the view-sized preview sphere keeps its silhouette within 0.1 pixel.

#include "../../surfaces/src/preview/sampling.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include "texgen/surfaces/preview/scene.hpp"

namespace texgen::surfaces {
namespace {

TEST(RenderSampling, StratifiedSamplesFillEveryCellOfAnExactGridOnce) {
  for (const int count : {2, 3, 4, 6, 7, 8, 12, 16, 32, 64}) {
    int rows = static_cast<int>(std::floor(std::sqrt(static_cast<double>(count))));
    while (count % rows != 0) --rows;
    const int columns = count / rows;
    std::set<std::pair<int, int>> cells;
    double mean_x = 0.0, mean_y = 0.0;
    for (int i = 0; i < count; ++i) {
      const glm::dvec2 p = render_detail::stratified(i, count, glm::dvec2(0.5));
      ASSERT_GE(p.x, 0.0);
      ASSERT_LT(p.x, 1.0);
      ASSERT_GE(p.y, 0.0);
      ASSERT_LT(p.y, 1.0);
      cells.insert({static_cast<int>(p.x * columns), static_cast<int>(p.y * rows)});
      mean_x += p.x / count;
      mean_y += p.y / count;
    }
    EXPECT_EQ(cells.size(), static_cast<std::size_t>(count)) << count << " samples";
    // Centred jitter: the samples' mean is the pixel centre (no bias).
    EXPECT_NEAR(mean_x, 0.5, 1e-12) << count;
    EXPECT_NEAR(mean_y, 0.5, 1e-12) << count;
  }
}

TEST(RenderSampling, ViewSizedSphereSilhouetteWithinATenthOfAPixel) {
  for (const int pixels : {64, 512, 2048}) {
    const SurfaceMesh sphere = preview_sphere_mesh_for_view(pixels);
    // Every latitude ring (constant y after the rotation to y-up) has `segments` vertices;
    // the largest group of equal y (poles excluded) counts them.
    std::map<double, std::size_t> by_height;
    for (const auto vh : sphere.mesh.vertices()) {
      const double y = sphere.mesh.point(vh)[1];
      if (std::abs(std::abs(y) - 1.0) > 1e-12) ++by_height[std::round(y * 1e9) / 1e9];
    }
    std::size_t equator = 0;
    for (const auto& [y, n] : by_height) equator = std::max(equator, n);
    ASSERT_GE(equator, 8u) << pixels;
    const double pi = 3.14159265358979323846;
    const double sagitta_px = 0.5 * pixels * (1.0 - std::cos(pi / static_cast<double>(equator)));
    EXPECT_LE(sagitta_px, 0.1) << pixels << " px, " << equator << " segments";
    EXPECT_LT(sphere.mesh.n_faces(), preview_sphere_mesh().mesh.n_faces()) << pixels;
  }
}

}  // namespace
}  // namespace texgen::surfaces
