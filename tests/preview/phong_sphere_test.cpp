// The preview sphere under one directional light against the closed-form Phong value of an
// exact unit sphere, pixel by pixel (away from the silhouette).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render_test_support.hpp"
#include "texgen/surfaces/preview/render.hpp"

namespace texgen::surfaces {
namespace {

using testing::pixel;
using testing::pixel_ray;

struct SphereCase {
  Material material;
  LightRig rig;
  Camera camera;
  RenderSettings settings;
};

SphereCase sphere_case(SpecularModel model) {
  SphereCase c;
  c.material.ka = glm::vec3(0.3f);
  c.material.kd = glm::vec3(0.6f, 0.5f, 0.4f);
  c.material.ks = glm::vec3(0.35f);
  c.material.shininess = 24.0;
  c.material.model = model;
  Light sun = testing::make_light(LightKind::directional, 0.9, 0.8);
  sun.direction = glm::normalize(glm::dvec3(-0.6, -0.5, -1.0));
  sun.ambient = glm::vec3(0.1f);
  c.rig.lights.push_back(sun);
  c.rig.global_ambient = glm::vec3(0.05f);
  c.camera.eye = {0.3, 0.4, 4.0};
  c.camera.target = {0.0, 0.0, 0.0};
  c.camera.vertical_fov_degrees = 35.0;
  c.settings.width = 160;
  c.settings.height = 128;
  c.settings.threads = 2;
  return c;
}

/// I of shared/design.md for the exact sphere, or -1 where the pixel is near the silhouette
/// (n.v < 0.25) or misses.
glm::dvec3 closed_form(const SphereCase& c, int x, int y) {
  const testing::PixelRay ray = pixel_ray(c.camera, c.settings.width, c.settings.height, x, y);
  const double b = glm::dot(ray.origin, ray.direction);
  const double disc = b * b - (glm::dot(ray.origin, ray.origin) - 1.0);
  if (disc <= 0.0) return glm::dvec3(-1.0);
  const glm::dvec3 p = ray.origin + (-b - std::sqrt(disc)) * ray.direction;
  const glm::dvec3 n = glm::normalize(p);
  const glm::dvec3 v = -ray.direction;
  if (glm::dot(n, v) < 0.25) return glm::dvec3(-1.0);
  const Light& light = c.rig.lights[0];
  const glm::dvec3 l = -light.direction;
  const double nl = glm::dot(n, l);
  double spec = 0.0;
  if (nl > 0.0) {
    spec = c.material.model == SpecularModel::phong
               ? std::pow(std::max(glm::dot(2.0 * nl * n - l, v), 0.0), c.material.shininess)
               : std::pow(std::max(glm::dot(n, glm::normalize(l + v)), 0.0), c.material.shininess);
  }
  const glm::dvec3 ka(c.material.ka), kd(c.material.kd), ks(c.material.ks);
  const glm::dvec3 value = ka * glm::dvec3(c.rig.global_ambient) + ka * glm::dvec3(light.ambient) +
                           kd * glm::dvec3(light.diffuse) * std::max(nl, 0.0) +
                           ks * glm::dvec3(light.specular) * spec;
  return glm::clamp(value, glm::dvec3(0.0), glm::dvec3(1.0));
}

void expect_matches_closed_form(const SphereCase& c) {
  const PreviewScene scene(preview_sphere_mesh());
  PreviewSurface surface;
  surface.material = c.material;
  const PreviewFrame frame = render_preview(scene, surface, c.rig, c.camera, c.settings);
  double sum = 0.0, worst = 0.0;
  std::size_t count = 0;
  for (int y = 0; y < c.settings.height; ++y) {
    for (int x = 0; x < c.settings.width; ++x) {
      const glm::dvec3 expected = closed_form(c, x, y);
      if (expected.x < 0.0) continue;
      const glm::dvec3 error = glm::abs(pixel(frame.color, x, y) - expected);
      for (int k = 0; k < 3; ++k) {
        sum += error[k];
        worst = std::max(worst, error[k]);
      }
      count += 3;
    }
  }
  ASSERT_GT(count, 3u * 5000u) << "the sphere should cover many pixels";
  EXPECT_LT(sum / static_cast<double>(count), 0.5 / 255.0);
  EXPECT_LT(worst, 2.0 / 255.0);
}

TEST(RenderPhongSphere, MatchesTheClosedFormPhongValuePerPixel) {
  expect_matches_closed_form(sphere_case(SpecularModel::phong));
}

TEST(RenderPhongSphere, BlinnPhongOptionMatchesItsClosedForm) {
  expect_matches_closed_form(sphere_case(SpecularModel::blinn_phong));
}

TEST(RenderPhongSphere, BlinnPhongDiffersFromPhongInTheHighlight) {
  const PreviewScene scene(preview_sphere_mesh());
  SphereCase phong = sphere_case(SpecularModel::phong);
  SphereCase blinn = sphere_case(SpecularModel::blinn_phong);
  PreviewSurface a, b;
  a.material = phong.material;
  b.material = blinn.material;
  const PreviewFrame fa = render_preview(scene, a, phong.rig, phong.camera, phong.settings);
  const PreviewFrame fb = render_preview(scene, b, blinn.rig, blinn.camera, blinn.settings);
  double largest = 0.0;
  for (int y = 0; y < phong.settings.height; ++y) {
    for (int x = 0; x < phong.settings.width; ++x) {
      largest = std::max(largest, glm::length(pixel(fa.color, x, y) - pixel(fb.color, x, y)));
    }
  }
  EXPECT_GT(largest, 0.05) << "the two lobes have different widths at the same exponent";
}

}  // namespace
}  // namespace texgen::surfaces
