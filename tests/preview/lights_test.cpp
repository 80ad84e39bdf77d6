// Point-light attenuation and the spot cone on a plane, pixel values against the formula.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render_test_support.hpp"
#include "texgen/surfaces/preview/render.hpp"

namespace texgen::surfaces {
namespace {

using testing::hit_on_plane;
using testing::pixel;
using testing::pixel_ray;

constexpr int kSize = 64;

RenderSettings small_settings() {
  RenderSettings settings;
  settings.width = kSize;
  settings.height = kSize;
  settings.threads = 2;
  return settings;
}

Material diffuse_only() {
  Material material;
  material.ka = glm::vec3(0.0f);
  material.kd = glm::vec3(1.0f);
  material.ks = glm::vec3(0.0f);
  return material;
}

TEST(RenderLights, PointLightAttenuationFollowsTheFormula) {
  const PreviewScene scene(preview_plane_mesh());
  Light light = testing::make_light(LightKind::point, 1.0, 0.0);
  light.position = {0.3, -0.2, 0.6};
  light.kc = 0.5;
  light.kl = 0.8;
  light.kq = 1.5;
  LightRig rig;
  rig.lights.push_back(light);
  PreviewSurface surface;
  surface.material = diffuse_only();
  const Camera camera = testing::top_camera();
  const PreviewFrame frame = render_preview(scene, surface, rig, camera, small_settings());
  int checked = 0;
  for (int y = 2; y < kSize; y += 5) {
    for (int x = 2; x < kSize; x += 5) {
      const glm::dvec3 p = hit_on_plane(pixel_ray(camera, kSize, kSize, x, y));
      if (std::abs(p.x) > 0.95 || std::abs(p.y) > 0.95) continue;
      const glm::dvec3 to_light = light.position - p;
      const double d = glm::length(to_light);
      const double expected = (to_light.z / d) / (light.kc + light.kl * d + light.kq * d * d);
      EXPECT_NEAR(pixel(frame.color, x, y).x, std::min(expected, 1.0), 2e-5) << x << "," << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(RenderLights, SpotLightIsConeLimitedWithCosinePowerFalloff) {
  const PreviewScene scene(preview_plane_mesh());
  Light spot = testing::make_light(LightKind::spot, 1.0, 0.0);
  spot.position = {0.1, 0.0, 1.0};
  spot.direction = {0.0, 0.0, -1.0};
  spot.cutoff_degrees = 30.0;
  spot.exponent = 6.0;
  spot.kc = 1.0;
  spot.kq = 0.25;
  LightRig rig;
  rig.lights.push_back(spot);
  PreviewSurface surface;
  surface.material = diffuse_only();
  const Camera camera = testing::top_camera();
  const PreviewFrame frame = render_preview(scene, surface, rig, camera, small_settings());
  const double cos_cutoff = std::cos(30.0 * std::numbers::pi / 180.0);
  int inside = 0, outside = 0;
  for (int y = 1; y < kSize; y += 3) {
    for (int x = 1; x < kSize; x += 3) {
      const glm::dvec3 p = hit_on_plane(pixel_ray(camera, kSize, kSize, x, y));
      if (std::abs(p.x) > 0.95 || std::abs(p.y) > 0.95) continue;
      const glm::dvec3 to_light = spot.position - p;
      const double d = glm::length(to_light);
      const double cos_phi = to_light.z / d;                // angle to the spot axis (0, 0, -1)
      if (std::abs(cos_phi - cos_cutoff) < 0.01) continue;  // too close to the cone's edge
      const double value = pixel(frame.color, x, y).x;
      if (cos_phi < cos_cutoff) {
        EXPECT_EQ(value, 0.0) << "outside the cone at " << x << "," << y;
        ++outside;
      } else {
        const double expected =
            std::pow(cos_phi, spot.exponent) * (to_light.z / d) / (spot.kc + spot.kq * d * d);
        EXPECT_NEAR(value, expected, 2e-5) << x << "," << y;
        ++inside;
      }
    }
  }
  EXPECT_GT(inside, 20);
  EXPECT_GT(outside, 20);
}

TEST(RenderLights, AmbientTermIsInsideTheAttenuationSum) {
  const PreviewScene scene(preview_plane_mesh());
  Light light = testing::make_light(LightKind::point, 0.0, 0.0);
  light.ambient = glm::vec3(0.8f);
  light.position = {0.0, 0.0, 1.0};
  light.kc = 1.0;
  light.kl = 1.0;
  LightRig rig;
  rig.global_ambient = glm::vec3(0.1f);
  rig.lights.push_back(light);
  PreviewSurface surface;
  surface.material.ka = glm::vec3(0.5f);
  surface.material.ks = glm::vec3(0.0f);
  const Camera camera = testing::top_camera();
  const PreviewFrame frame = render_preview(scene, surface, rig, camera, small_settings());
  const int x = 40, y = 20;
  const glm::dvec3 p = hit_on_plane(pixel_ray(camera, kSize, kSize, x, y));
  const double d = glm::length(light.position - p);
  const double expected = 0.5 * 0.1 + 0.5 * 0.8 / (1.0 + d);
  EXPECT_NEAR(pixel(frame.color, x, y).x, expected, 2e-5);
}

TEST(RenderLights, AreaLightGivesAPenumbraBetweenUmbraAndFullLight) {
  // A wall z in [0, 0.5] along y at x = 0 hides the area light from part of the floor.
  RawMesh raw;
  for (const glm::dvec3& p : {glm::dvec3(-1, -1, 0), glm::dvec3(1, -1, 0), glm::dvec3(1, 1, 0),
                              glm::dvec3(-1, 1, 0), glm::dvec3(0, -2, 0.01), glm::dvec3(0, 2, 0.01),
                              glm::dvec3(0, 2, 0.5), glm::dvec3(0, -2, 0.5)}) {
    raw.add_vertex(p);
  }
  raw.add_face({0, 1, 2, 3});
  raw.add_face({4, 5, 6, 7});
  const PreviewScene scene(build_surface_mesh(raw));
  Light area = testing::make_light(LightKind::area, 1.0, 0.0);
  area.position = {-0.5, 0.0, 1.0};
  area.edge_u = {0.6, 0.0, 0.0};
  area.edge_v = {0.0, 0.6, 0.0};
  area.samples = 6;
  LightRig rig;
  rig.lights.push_back(area);
  PreviewSurface surface;
  surface.material = diffuse_only();
  const Camera camera = testing::top_camera(3.0, 45.0);
  RenderSettings settings = small_settings();
  settings.width = 128;
  const PreviewFrame frame = render_preview(scene, surface, rig, camera, settings);
  rig.lights[0].shadows = false;
  const PreviewFrame unshadowed = render_preview(scene, surface, rig, camera, settings);
  // Along the row through y = 0, the floor right of the wall (object x in [0.2, 0.8] is the
  // penumbra) goes from umbra to full light.
  const int y = kSize / 2;
  int umbra = 0, penumbra = 0, full = 0;
  for (int x = 0; x < settings.width; ++x) {
    const glm::dvec3 p = hit_on_plane(pixel_ray(camera, settings.width, kSize, x, y));
    if (p.x < 0.05 || p.x > 0.95) continue;
    const double ratio = pixel(frame.color, x, y).x / pixel(unshadowed.color, x, y).x;
    if (p.x < 0.15) {
      EXPECT_LT(ratio, 0.02) << "umbra at x = " << p.x;
      ++umbra;
    } else if (p.x > 0.25 && p.x < 0.75) {
      EXPECT_GT(ratio, 0.02) << "penumbra at x = " << p.x;
      EXPECT_LT(ratio, 0.98) << "penumbra at x = " << p.x;
      ++penumbra;
    } else if (p.x > 0.85) {
      EXPECT_GT(ratio, 0.98) << "full light at x = " << p.x;
      ++full;
    }
  }
  EXPECT_GT(umbra, 0);
  EXPECT_GT(full, 0);
  EXPECT_GT(penumbra, 3) << "soft shadows have a gradual edge";
}

}  // namespace
}  // namespace texgen::surfaces
