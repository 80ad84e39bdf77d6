// Bump mapping from the height map against the analytic normal of a known height field, and
// tangent-space normal maps (OpenGL convention, the tangent_frame.hpp basis).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render_test_support.hpp"
#include "texgen/surfaces/preview/render.hpp"

namespace texgen::surfaces {
namespace {

using testing::pixel;
using testing::pixel_ray;

constexpr double kPi = std::numbers::pi;
constexpr double kAmplitude = 0.05;  // object units

double height(double u, double v) {
  return kAmplitude * std::sin(2 * kPi * u) * std::cos(2 * kPi * v);
}
glm::dvec2 height_uv_gradient(double u, double v) {
  return {2 * kPi * kAmplitude * std::cos(2 * kPi * u) * std::cos(2 * kPi * v),
          -2 * kPi * kAmplitude * std::sin(2 * kPi * u) * std::sin(2 * kPi * v)};
}
/// The preview plane maps uv [0,1] to x, y in [-1, 1]: two object units per uv unit.
glm::dvec3 analytic_normal(double u, double v) {
  const glm::dvec2 g = height_uv_gradient(u, v) / 2.0;
  return glm::normalize(glm::dvec3(-g.x, -g.y, 1.0));
}

double degrees_between(const glm::dvec3& a, const glm::dvec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) * 180.0 /
         kPi;
}

struct PlaneRender {
  Camera camera = testing::top_camera(3.0, 40.0);
  RenderSettings settings;
  PlaneRender() {
    settings.width = settings.height = 96;
    settings.aovs.normal = true;
  }
  PreviewFrame render(const core::TextureSet& set, NormalSource normals) const {
    const PreviewScene scene(preview_plane_mesh());
    const PreviewMaps maps(set);
    PreviewSurface surface;
    surface.maps = &maps;
    surface.normals = normals;
    LightRig rig;
    Light light = testing::make_light(LightKind::directional, 1.0, 0.0);
    light.direction = {0.0, 0.0, -1.0};
    rig.lights.push_back(light);
    return render_preview(scene, surface, rig, camera, settings);
  }
  /// Calls check(x, y, u, v) for the pixels well inside the plane.
  template <typename Check>
  int for_inner_pixels(Check check) const {
    int count = 0;
    for (int y = 0; y < settings.height; ++y) {
      for (int x = 0; x < settings.width; ++x) {
        const glm::dvec3 p =
            testing::hit_on_plane(pixel_ray(camera, settings.width, settings.height, x, y));
        if (std::abs(p.x) > 0.9 || std::abs(p.y) > 0.9) continue;
        check(x, y, 0.5 * (p.x + 1.0), 0.5 * (p.y + 1.0));
        ++count;
      }
    }
    return count;
  }
};

core::TextureSet wave_set(bool with_normal_map) {
  return testing::make_set(
      256, [](double, double) { return glm::dvec3(0.5); }, height,
      [with_normal_map](double u, double v) {
        return with_normal_map ? analytic_normal(u, v) : glm::dvec3(0.0, 0.0, 1.0);
      });
}

TEST(RenderMaps, BumpNormalOfAKnownHeightFieldMatchesTheAnalyticNormal) {
  const PlaneRender plane;
  const PreviewFrame frame = plane.render(wave_set(false), NormalSource::bump);
  double worst = 0.0;
  const int count = plane.for_inner_pixels([&](int x, int y, double u, double v) {
    worst = std::max(worst, degrees_between(pixel(frame.normal, x, y), analytic_normal(u, v)));
  });
  EXPECT_GT(count, 4000);
  EXPECT_LT(worst, 0.25) << "degrees";
  // The field tilts normals by up to ~9 degrees: the check is not trivially met by +Z.
  EXPECT_GT(degrees_between(analytic_normal(0.0, 0.0), {0, 0, 1}), 8.0);
}

TEST(RenderMaps, ZeroBumpScaleLeavesTheGeometricNormal) {
  const PreviewScene scene(preview_plane_mesh());
  const core::TextureSet set = wave_set(false);
  const PreviewMaps maps(set);
  const PlaneRender plane;
  PreviewSurface surface;
  surface.maps = &maps;
  surface.bump_scale = 0.0;
  const PreviewFrame flat = render_preview(scene, surface, {}, plane.camera, plane.settings);
  plane.for_inner_pixels([&](int x, int y, double, double) {
    EXPECT_EQ(pixel(flat.normal, x, y), glm::dvec3(0.0, 0.0, 1.0));
  });
}

TEST(RenderMaps, FlatNormalMapGivesTheGeometricShading) {
  const PreviewScene scene(preview_sphere_mesh());
  const core::TextureSet set = testing::flat_set(32, 0.7);
  const PreviewMaps maps(set);
  LightRig rig;
  Light light = testing::make_light(LightKind::directional, 0.8, 0.6);
  light.direction = glm::normalize(glm::dvec3(-0.3, -0.5, -1.0));
  rig.lights.push_back(light);
  RenderSettings settings;
  settings.width = settings.height = 64;
  const Camera camera = frame_bounding_sphere({0, 0, 0}, 1.0, 1.0);
  PreviewSurface mapped;
  mapped.maps = &maps;
  mapped.normals = NormalSource::normal_map;
  PreviewSurface geometric = mapped;
  geometric.normals = NormalSource::geometric;
  const PreviewFrame a = render_preview(scene, mapped, rig, camera, settings);
  const PreviewFrame b = render_preview(scene, geometric, rig, camera, settings);
  double worst = 0.0;
  for (int y = 0; y < settings.height; ++y) {
    for (int x = 0; x < settings.width; ++x) {
      worst = std::max(worst, glm::length(pixel(a.color, x, y) - pixel(b.color, x, y)));
    }
  }
  EXPECT_LT(worst, 1e-5);
}

TEST(RenderMaps, NormalMapAxesFollowTheOpenGLConvention) {
  const PlaneRender plane;
  const double s = std::sin(0.4), c = std::cos(0.4);
  for (const glm::dvec3 tangent_normal : {glm::dvec3(s, 0.0, c), glm::dvec3(0.0, s, c)}) {
    const core::TextureSet set = testing::make_set(
        8, [](double, double) { return glm::dvec3(0.5); }, [](double, double) { return 0.0; },
        [&](double, double) { return tangent_normal; });
    const PreviewFrame frame = plane.render(set, NormalSource::normal_map);
    // On the plane, tangent = +x (along +u) and bitangent = +y (along +v).
    plane.for_inner_pixels([&](int x, int y, double, double) {
      EXPECT_LT(degrees_between(pixel(frame.normal, x, y), tangent_normal), 1e-3);
    });
  }
}

TEST(RenderMaps, NormalMapOfTheHeightFieldAgreesWithBumpMapping) {
  const PlaneRender plane;
  const core::TextureSet set = wave_set(true);
  const PreviewFrame bumped = plane.render(set, NormalSource::bump);
  const PreviewFrame mapped = plane.render(set, NormalSource::normal_map);
  double worst = 0.0;
  plane.for_inner_pixels([&](int x, int y, double, double) {
    worst =
        std::max(worst, degrees_between(pixel(bumped.normal, x, y), pixel(mapped.normal, x, y)));
  });
  EXPECT_LT(worst, 0.3) << "degrees";
}

}  // namespace
}  // namespace texgen::surfaces
