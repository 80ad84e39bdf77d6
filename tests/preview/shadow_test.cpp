// Hard shadows: a cube above a plane under a directional light leaves only the ambient term
// where the light is blocked, and the full Phong value elsewhere.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render_test_support.hpp"
#include "texgen/surfaces/mesh/generators.hpp"
#include "texgen/surfaces/preview/render.hpp"

namespace texgen::surfaces {
namespace {

using testing::pixel;
using testing::pixel_ray;

constexpr double kHalf = 0.2;                 // cube half edge
const glm::dvec3 kCubeCentre(0.0, 0.0, 0.5);  // above the plane z = 0

/// Slab test against the cube: true when the ray from `origin` along `d` meets it.
bool hits_cube(const glm::dvec3& origin, const glm::dvec3& d, double margin) {
  double near = 0.0, far = 1e30;
  for (int k = 0; k < 3; ++k) {
    const double lo = kCubeCentre[k] - kHalf - margin, hi = kCubeCentre[k] + kHalf + margin;
    if (std::abs(d[k]) < 1e-15) {
      if (origin[k] < lo || origin[k] > hi) return false;
      continue;
    }
    double t0 = (lo - origin[k]) / d[k], t1 = (hi - origin[k]) / d[k];
    if (t0 > t1) std::swap(t0, t1);
    near = std::max(near, t0);
    far = std::min(far, t1);
  }
  return near <= far;
}

SurfaceMesh plane_with_cube() {
  RawMesh raw;
  for (const glm::dvec3& p :
       {glm::dvec3(-1, -1, 0), glm::dvec3(1, -1, 0), glm::dvec3(1, 1, 0), glm::dvec3(-1, 1, 0)}) {
    raw.add_vertex(p);
  }
  raw.add_face({0, 1, 2, 3});
  const RawMesh cube = make_cube(2.0 * kHalf);
  const std::uint32_t base = static_cast<std::uint32_t>(raw.positions.size());
  for (const glm::dvec3& p : cube.positions) raw.add_vertex(p + kCubeCentre);
  for (std::size_t f = 0; f < cube.face_count(); ++f) {
    std::vector<std::uint32_t> face;
    for (const std::uint32_t v : cube.face(f)) face.push_back(base + v);
    raw.add_face(face);
  }
  return build_surface_mesh(raw);
}

TEST(RenderShadow, OccludedPointsGetOnlyTheAmbientTerm) {
  const PreviewScene scene(plane_with_cube());
  Light sun = testing::make_light(LightKind::directional, 0.7, 0.0);
  sun.ambient = glm::vec3(0.2f);
  sun.direction = glm::normalize(glm::dvec3(1.0, 0.3, -1.0));
  LightRig rig;
  rig.global_ambient = glm::vec3(0.1f);
  rig.lights.push_back(sun);
  PreviewSurface surface;
  surface.material.ka = glm::vec3(0.5f);
  surface.material.kd = glm::vec3(0.8f);
  surface.material.ks = glm::vec3(0.0f);
  const Camera camera = testing::top_camera(3.0, 45.0);
  RenderSettings settings;
  settings.width = settings.height = 96;
  const PreviewFrame frame = render_preview(scene, surface, rig, camera, settings);

  const glm::dvec3 l = -sun.direction;
  const double ambient = 0.5 * 0.1 + 0.5 * 0.2;
  const double lit = ambient + 0.8 * 0.7 * l.z;
  int shadowed = 0, unshadowed = 0;
  for (int y = 0; y < settings.height; ++y) {
    for (int x = 0; x < settings.width; ++x) {
      const testing::PixelRay ray = pixel_ray(camera, settings.width, settings.height, x, y);
      if (hits_cube(ray.origin, ray.direction, 0.02)) continue;  // sees the cube
      const glm::dvec3 p = testing::hit_on_plane(ray);
      if (std::abs(p.x) > 0.97 || std::abs(p.y) > 0.97) continue;
      const bool inside = hits_cube(p, l, -0.02);   // surely in the shadow
      const bool outside = !hits_cube(p, l, 0.02);  // surely lit
      const double value = pixel(frame.color, x, y).x;
      if (inside) {
        EXPECT_NEAR(value, ambient, 1e-5) << x << "," << y;
        ++shadowed;
      } else if (outside) {
        EXPECT_NEAR(value, lit, 1e-5) << x << "," << y;
        ++unshadowed;
      }
    }
  }
  EXPECT_GT(shadowed, 100);
  EXPECT_GT(unshadowed, 1000);
}

TEST(RenderShadow, LightsWithoutShadowsLightThroughOccluders) {
  const PreviewScene scene(plane_with_cube());
  Light sun = testing::make_light(LightKind::directional, 0.7, 0.0);
  sun.direction = glm::normalize(glm::dvec3(1.0, 0.3, -1.0));
  sun.shadows = false;
  LightRig rig;
  rig.lights.push_back(sun);
  PreviewSurface surface;
  surface.material.ks = glm::vec3(0.0f);
  const Camera camera = testing::top_camera(3.0, 45.0);
  RenderSettings settings;
  settings.width = settings.height = 48;
  const PreviewFrame frame = render_preview(scene, surface, rig, camera, settings);
  EXPECT_EQ(frame.stats.shadow_rays, 0u);
  // The point where the shadow's centre would be gets the full diffuse term.
  const glm::dvec3 shadow_centre = kCubeCentre + (-kCubeCentre.z / sun.direction.z) * sun.direction;
  for (int y = 0; y < settings.height; ++y) {
    for (int x = 0; x < settings.width; ++x) {
      const testing::PixelRay ray = pixel_ray(camera, settings.width, settings.height, x, y);
      const glm::dvec3 p = testing::hit_on_plane(ray);
      if (glm::length(p - shadow_centre) < 0.05 && !hits_cube(ray.origin, ray.direction, 0.02)) {
        EXPECT_NEAR(pixel(frame.color, x, y).x, 0.7 * -sun.direction.z, 1e-5);
      }
    }
  }
}

}  // namespace
}  // namespace texgen::surfaces
