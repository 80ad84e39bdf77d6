// Bad scenes, settings, cameras and light files are refused with core::Error.

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <tuple>

#include "render_test_support.hpp"
#include "texgen/core/error.hpp"
#include "texgen/surfaces/mesh/generators.hpp"
#include "texgen/surfaces/preview/render.hpp"

namespace texgen::surfaces {
namespace {

std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const core::Error& error) {
    return error.what();
  }
  return "";
}

TEST(RenderErrors, EmptySceneIsRefused) {
  RawMesh raw;
  raw.add_vertex({0, 0, 0});
  const SurfaceMesh empty = build_surface_mesh(raw);
  EXPECT_NE(error_of([&] { PreviewScene scene(empty); }).find("no faces"), std::string::npos);
}

TEST(RenderErrors, ZeroSizeImagesAndBadSampleCountsAreRefused) {
  const PreviewScene scene(preview_plane_mesh());
  for (const auto& [w, h, spp] : {std::tuple{0, 10, 1}, std::tuple{10, 0, 1}, std::tuple{-1, 4, 1},
                                  std::tuple{16385, 4, 1}, std::tuple{8, 8, 0}}) {
    RenderSettings settings;
    settings.width = w;
    settings.height = h;
    settings.spp = spp;
    EXPECT_FALSE(
        error_of([&] { render_preview(scene, {}, {}, testing::top_camera(), settings); }).empty())
        << w << "x" << h << " spp " << spp;
  }
}

TEST(RenderErrors, DegenerateCamerasAreRefused) {
  const PreviewScene scene(preview_plane_mesh());
  RenderSettings settings;
  settings.width = settings.height = 8;
  Camera same = testing::top_camera();
  same.target = same.eye;
  Camera parallel_up = testing::top_camera();
  parallel_up.up = {0, 0, 1};
  Camera wide = testing::top_camera();
  wide.vertical_fov_degrees = 180.0;
  for (const Camera& camera : {same, parallel_up, wide}) {
    EXPECT_FALSE(error_of([&] { render_preview(scene, {}, {}, camera, settings); }).empty());
  }
}

TEST(RenderErrors, LightInsideAClosedMeshIsRefused) {
  const PreviewScene scene(preview_sphere_mesh());
  LightRig rig;
  Light inside = testing::make_light(LightKind::point, 1, 1);
  inside.name = "bulb";
  inside.position = {0.1, 0.2, 0.0};
  rig.lights.push_back(inside);
  const std::string message = error_of([&] { check_lights_outside(scene, rig); });
  EXPECT_NE(message.find("bulb"), std::string::npos) << message;
  EXPECT_NE(message.find("inside"), std::string::npos) << message;
  rig.lights[0].position = {0.0, 0.0, 1.5};
  EXPECT_EQ(error_of([&] { check_lights_outside(scene, rig); }), "");
}

TEST(RenderErrors, OpenMeshesDoNotEncloseLights) {
  const PreviewScene scene(build_surface_mesh(make_sphere_with_hole(16, 32, 3)));
  EXPECT_FALSE(scene.encloses({0.0, 0.0, 0.0}));
}

TEST(RenderErrors, MapsAndFieldTogetherAreRefused) {
  const PreviewScene scene(preview_plane_mesh());
  const core::TextureSet set = testing::flat_set();
  const PreviewMaps maps(set);
  PreviewSurface both;
  both.maps = &maps;
  struct Dummy : core::Field {
    void evaluate(std::span<const core::SurfaceSample>,
                  std::span<core::FieldSample>) const override {}
    float height_amplitude() const override { return 0; }
    std::string generator() const override { return "dummy"; }
    nlohmann::json parameters() const override { return {}; }
  } dummy;
  both.field = &dummy;
  RenderSettings settings;
  settings.width = settings.height = 8;
  EXPECT_FALSE(
      error_of([&] { render_preview(scene, both, {}, testing::top_camera(), settings); }).empty());
}

TEST(RenderErrors, MapsOfDifferentSizesAreRefused) {
  core::TextureSet set = testing::flat_set(16);
  set.normal.reset(OIIO::ImageSpec(8, 16, 3, OIIO::TypeDesc::FLOAT));
  EXPECT_NE(error_of([&] { PreviewMaps maps(set); }).find("size"), std::string::npos);
}

}  // namespace
}  // namespace texgen::surfaces
