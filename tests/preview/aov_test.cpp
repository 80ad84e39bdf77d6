// AOVs (normal, uv, depth, albedo) of a textured plane seen from above, against the exact
// values at each pixel's centre; zero where rays miss.

#include <gtest/gtest.h>

#include <cmath>

#include "render_test_support.hpp"
#include "texgen/surfaces/preview/render.hpp"

namespace texgen::surfaces {
namespace {

using testing::pixel;
using testing::pixel_ray;

TEST(RenderAovs, NormalUvDepthAndAlbedoMatchTheGeometry) {
  const PreviewScene scene(preview_plane_mesh());
  const core::TextureSet set = testing::flat_set(16, 0.25);
  const PreviewMaps maps(set);
  PreviewSurface surface;
  surface.maps = &maps;
  const Camera camera = testing::top_camera(3.0, 60.0);  // wide: the plane does not fill it
  RenderSettings settings;
  settings.width = 80;
  settings.height = 64;
  settings.aovs = {true, true, true, true};
  const PreviewFrame frame =
      render_preview(scene, surface, studio_lights({}, 1.0, {0, 0, 1}), camera, settings);
  ASSERT_TRUE(frame.normal.initialized() && frame.uv.initialized() && frame.depth.initialized() &&
              frame.albedo.initialized());
  EXPECT_EQ(frame.depth.nchannels(), 1);
  int hits = 0, misses = 0;
  for (int y = 0; y < settings.height; ++y) {
    for (int x = 0; x < settings.width; ++x) {
      const testing::PixelRay ray = pixel_ray(camera, settings.width, settings.height, x, y);
      const glm::dvec3 p = testing::hit_on_plane(ray);
      const double edge = std::max(std::abs(p.x), std::abs(p.y));
      if (std::abs(edge - 1.0) < 0.05) continue;  // pixels on the plane's border
      if (edge > 1.0) {
        EXPECT_EQ(pixel(frame.normal, x, y), glm::dvec3(0.0));
        EXPECT_EQ(pixel(frame.uv, x, y), glm::dvec3(0.0));
        EXPECT_EQ(pixel(frame.depth, x, y).x, 0.0);
        EXPECT_EQ(pixel(frame.albedo, x, y), glm::dvec3(0.0));
        ++misses;
        continue;
      }
      EXPECT_LT(glm::length(pixel(frame.normal, x, y) - glm::dvec3(0, 0, 1)), 1e-6);
      const glm::dvec3 uv = pixel(frame.uv, x, y);
      EXPECT_NEAR(uv.x, 0.5 * (p.x + 1.0), 1e-5);
      EXPECT_NEAR(uv.y, 0.5 * (p.y + 1.0), 1e-5);
      EXPECT_NEAR(pixel(frame.depth, x, y).x, glm::length(p - camera.eye), 1e-5);
      EXPECT_LT(glm::length(pixel(frame.albedo, x, y) - glm::dvec3(0.25)), 1e-6);
      ++hits;
    }
  }
  EXPECT_GT(hits, 1000);
  EXPECT_GT(misses, 500);
}

TEST(RenderAovs, OnlyRequestedAovsAreMade) {
  const PreviewScene scene(preview_plane_mesh());
  RenderSettings settings;
  settings.width = settings.height = 16;
  settings.aovs.depth = true;
  const PreviewFrame frame = render_preview(scene, {}, {}, testing::top_camera(), settings);
  EXPECT_TRUE(frame.depth.initialized());
  EXPECT_FALSE(frame.normal.initialized());
  EXPECT_FALSE(frame.uv.initialized());
  EXPECT_FALSE(frame.albedo.initialized());
}

}  // namespace
}  // namespace texgen::surfaces
