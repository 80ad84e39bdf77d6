// Procedural direct mode: the solid field evaluated at each hit agrees with the same field
// baked to maps, and needs no uvs.

#include <gtest/gtest.h>

#include <cmath>

#include "render_test_support.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/tile_domain.hpp"
#include "texgen/procedural/solid.hpp"
#include "texgen/surfaces/preview/render.hpp"

namespace texgen::surfaces {
namespace {

using testing::pixel;

/// The unit square [0,1]^2 in z = 0 with uv = (x, y): the tile bake_tile covers at extent 1.
SurfaceMesh unit_square() {
  RawMesh raw;
  raw.add_vertex({0, 0, 0});
  raw.add_vertex({1, 0, 0});
  raw.add_vertex({1, 1, 0});
  raw.add_vertex({0, 1, 0});
  const std::uint32_t quad[4] = {0, 1, 2, 3};
  const glm::dvec2 uvs[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  raw.add_face(quad, uvs);
  return build_surface_mesh(raw);
}

TEST(RenderDirect, DirectFieldAgreesWithItsBakedMaps) {
  const auto field = procedural::make_solid("marble", nlohmann::json::object(), {});
  core::TileDomain domain;
  domain.size = 256;
  const core::TextureSet set = core::bake_tile(*field, domain, 2, core::Progress::silent());
  const PreviewMaps maps(set);
  const PreviewScene scene(unit_square());
  Camera camera = testing::top_camera(2.0, 28.0);
  camera.eye = {0.5, 0.5, 2.0};
  camera.target = {0.5, 0.5, 0.0};
  RenderSettings settings;
  settings.width = settings.height = 96;
  settings.aovs.albedo = true;
  PreviewSurface baked;
  baked.maps = &maps;
  PreviewSurface direct;
  direct.field = field.get();
  const LightRig rig = studio_lights({0.5, 0.5, 0.0}, 0.7, {0, 0, 1});
  const PreviewFrame a = render_preview(scene, baked, rig, camera, settings);
  const PreviewFrame b = render_preview(scene, direct, rig, camera, settings);
  double sum = 0.0;
  int count = 0;
  double spread = 0.0;
  const glm::dvec3 first = pixel(b.albedo, 48, 48);
  for (int y = 4; y < settings.height - 4; ++y) {
    for (int x = 4; x < settings.width - 4; ++x) {
      sum += glm::length(pixel(a.albedo, x, y) - pixel(b.albedo, x, y));
      spread = std::max(spread, glm::length(pixel(b.albedo, x, y) - first));
      ++count;
    }
  }
  EXPECT_LT(sum / count, 0.02) << "mean colour difference, baked vs direct";
  EXPECT_GT(spread, 0.1) << "the pattern varies: agreement is not trivial";
}

TEST(RenderDirect, NeedsNoUvsWhileMapsDo) {
  RawMesh raw;
  raw.add_vertex({-1, -1, 0});
  raw.add_vertex({1, -1, 0});
  raw.add_vertex({0, 1, 0});
  raw.add_face({0, 1, 2});
  const PreviewScene scene(build_surface_mesh(raw));
  ASSERT_FALSE(scene.has_uvs());
  const auto field = procedural::make_solid("granite", nlohmann::json::object(), {});
  RenderSettings settings;
  settings.width = settings.height = 16;
  PreviewSurface direct;
  direct.field = field.get();
  EXPECT_NO_THROW(render_preview(scene, direct, {}, testing::top_camera(), settings));
  const core::TextureSet set = testing::flat_set();
  const PreviewMaps maps(set);
  PreviewSurface mapped;
  mapped.maps = &maps;
  try {
    render_preview(scene, mapped, {}, testing::top_camera(), settings);
    FAIL() << "maps on a mesh without uvs must be refused";
  } catch (const core::Error& error) {
    EXPECT_NE(std::string(error.what()).find("has no uvs"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace texgen::surfaces
