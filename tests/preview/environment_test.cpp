// Environment maps: a perfect mirror sphere (ka = kd = 0, ks = 1, reflectivity 1, no
// lights) shows exactly the environment in each pixel's mirror direction, and the map is
// the background where rays miss.

#include <gtest/gtest.h>

#include <cmath>

#include "render_test_support.hpp"
#include "texgen/surfaces/preview/render.hpp"

namespace texgen::surfaces {
namespace {

using testing::pixel;
using testing::pixel_ray;

constexpr int kSize = 64;
const glm::dvec3 kSky(0.9, 0.6, 0.2);
const glm::dvec3 kGround(0.1, 0.3, 0.7);

/// A lat-long map (rows from the top = +y) of `width` x `height` texels whose upper half is
/// `top` and lower half `bottom`.
OIIO::ImageBuf two_colour_latlong(const glm::dvec3& top, const glm::dvec3& bottom, int width = 32,
                                  int height = 16) {
  OIIO::ImageBuf image(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT));
  for (int y = 0; y < height; ++y) {
    const glm::dvec3& c = y < height / 2 ? top : bottom;
    const float rgb[3] = {static_cast<float>(c.x), static_cast<float>(c.y),
                          static_cast<float>(c.z)};
    for (int x = 0; x < width; ++x) image.setpixel(x, y, rgb);
  }
  return image;
}

PreviewSurface mirror(const PreviewEnvironment& environment) {
  PreviewSurface surface;
  surface.material.ka = glm::vec3(0.0f);
  surface.material.kd = glm::vec3(0.0f);
  surface.material.ks = glm::vec3(1.0f);
  surface.material.reflectivity = 1.0;
  surface.normals = NormalSource::geometric;
  surface.environment = &environment;
  return surface;
}

Camera front_camera() {
  Camera camera;
  camera.eye = {0.0, 0.0, 4.0};
  camera.target = {0.0, 0.0, 0.0};
  camera.vertical_fov_degrees = 40.0;
  return camera;
}

/// Where the pixel's ray meets the unit sphere at the origin, if it does well inside the
/// silhouette (cosine between normal and view > 0.2): the unit mirror direction there.
bool mirror_direction(const Camera& camera, int x, int y, glm::dvec3& reflected) {
  const testing::PixelRay ray = pixel_ray(camera, kSize, kSize, x, y);
  const double b = glm::dot(ray.origin, ray.direction);
  const double c = glm::dot(ray.origin, ray.origin) - 1.0;
  const double disc = b * b - c;
  if (disc <= 0.0) return false;
  const glm::dvec3 p = ray.origin + (-b - std::sqrt(disc)) * ray.direction;
  const glm::dvec3 v = -ray.direction;
  if (glm::dot(p, v) < 0.2) return false;
  reflected = 2.0 * glm::dot(p, v) * p - v;
  return true;
}

RenderSettings small_settings() {
  RenderSettings settings;
  settings.width = settings.height = kSize;
  return settings;
}

TEST(RenderEnvironment, MirrorSphereUnderAConstantEnvironmentReflectsItsColour) {
  const glm::dvec3 colour(0.2, 0.5, 0.8);
  const PreviewEnvironment environment(two_colour_latlong(colour, colour));
  const PreviewScene scene(preview_sphere_mesh());
  const Camera camera = front_camera();
  const PreviewFrame frame =
      render_preview(scene, mirror(environment), LightRig{}, camera, small_settings());
  int sphere = 0, background = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      glm::dvec3 reflected;
      const testing::PixelRay ray = pixel_ray(camera, kSize, kSize, x, y);
      const bool inside = mirror_direction(camera, x, y, reflected);
      const bool misses = glm::length(glm::cross(ray.direction, ray.origin)) > 1.05;
      if (!inside && !misses) continue;  // the silhouette
      EXPECT_LT(glm::length(pixel(frame.color, x, y) - colour), 1e-6) << x << ", " << y;
      ++(inside ? sphere : background);
    }
  }
  EXPECT_GT(sphere, 1000);
  EXPECT_GT(background, 500);
}

TEST(RenderEnvironment, MirrorSphereShowsTheSkyAboveAndTheGroundBelow) {
  const PreviewEnvironment environment(two_colour_latlong(kSky, kGround));
  const PreviewScene scene(preview_sphere_mesh());
  const Camera camera = front_camera();
  const PreviewFrame frame =
      render_preview(scene, mirror(environment), LightRig{}, camera, small_settings());
  int sky = 0, ground = 0;
  bool zenith_seen = false;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      glm::dvec3 reflected;
      if (!mirror_direction(camera, x, y, reflected)) continue;
      // Half a texel of the 16-row map around the horizon blends the two colours.
      if (std::abs(reflected.y) < 0.15) continue;
      const glm::dvec3 expected = reflected.y > 0.0 ? kSky : kGround;
      EXPECT_LT(glm::length(pixel(frame.color, x, y) - expected), 1e-6)
          << x << ", " << y << " reflects (" << reflected.x << ", " << reflected.y << ", "
          << reflected.z << ")";
      ++(reflected.y > 0.0 ? sky : ground);
      zenith_seen = zenith_seen || reflected.y > 0.999;
    }
  }
  EXPECT_GT(sky, 500);
  EXPECT_GT(ground, 500);
  EXPECT_TRUE(zenith_seen) << "no pixel reflects the direction straight up";
  // Rays that miss see the map straight on: sky in the top row, ground in the bottom one.
  EXPECT_LT(glm::length(pixel(frame.color, kSize / 2, 0) - kSky), 1e-6);
  EXPECT_LT(glm::length(pixel(frame.color, kSize / 2, kSize - 1) - kGround), 1e-6);
}

}  // namespace
}  // namespace texgen::surfaces
