// The same scene gives bit-identical images with 1 and 2 threads (supersampled, area light,
// textures, AOVs), and repeated renders are identical.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "render_test_support.hpp"
#include "texgen/surfaces/mesh/generators.hpp"
#include "texgen/surfaces/preview/render.hpp"

namespace texgen::surfaces {
namespace {

std::vector<float> values(const OIIO::ImageBuf& image) {
  std::vector<float> out(image.roi().npixels() * static_cast<std::size_t>(image.nchannels()));
  image.get_pixels(image.roi(), OIIO::TypeDesc::FLOAT, out.data());
  return out;
}

PreviewFrame render_with_threads(int threads) {
  const PreviewScene scene(build_surface_mesh(make_torus(48, 24)));
  const core::TextureSet set = testing::make_set(
      64, [](double u, double v) { return glm::dvec3(u, v, 0.5 + 0.5 * std::sin(20 * u * v)); },
      [](double u, double v) { return 0.01 * std::sin(30 * u) * std::cos(20 * v); },
      [](double, double) { return glm::dvec3(0, 0, 1); });
  const PreviewMaps maps(set);
  PreviewSurface surface;
  surface.maps = &maps;
  const Camera camera =
      frame_bounding_sphere(scene.bounding_center(), scene.bounding_radius(), 1.25, 10.0, 50.0);
  LightRig rig = studio_lights(scene.bounding_center(), scene.bounding_radius(),
                               glm::normalize(camera.eye - camera.target));
  Light area = testing::make_light(LightKind::area, 0.5, 0.5);
  area.position = {0.0, 3.0, 1.0};
  area.samples = 3;
  rig.lights.push_back(area);
  RenderSettings settings;
  settings.width = 75;  // not a multiple of the tile size
  settings.height = 60;
  settings.spp = 5;
  settings.threads = threads;
  settings.aovs = {true, true, true, true};
  return render_preview(scene, surface, rig, camera, settings);
}

TEST(RenderDeterminism, OneAndTwoThreadsGiveIdenticalBits) {
  const PreviewFrame one = render_with_threads(1);
  const PreviewFrame two = render_with_threads(2);
  EXPECT_EQ(values(one.color), values(two.color));
  EXPECT_EQ(values(one.normal), values(two.normal));
  EXPECT_EQ(values(one.uv), values(two.uv));
  EXPECT_EQ(values(one.depth), values(two.depth));
  EXPECT_EQ(values(one.albedo), values(two.albedo));
  EXPECT_EQ(one.stats.shadow_rays, two.stats.shadow_rays);
  EXPECT_EQ(one.stats.primary_rays, 75u * 60u * 5u);
}

TEST(RenderDeterminism, RepeatedRendersAreIdentical) {
  EXPECT_EQ(values(render_with_threads(2).color), values(render_with_threads(2).color));
}

}  // namespace
}  // namespace texgen::surfaces
