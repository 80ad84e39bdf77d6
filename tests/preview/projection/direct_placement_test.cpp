// Direct mode places the solid field on the object as `texgen mesh` baked it (the manifest's
// object_frame), so direct and baked albedo agree on meshes of any size and position
// (issue 13 §1: a 150-unit mesh at y = 21 rendered one flat colour in direct mode).

#include <gtest/gtest.h>

#include <cmath>

#include "render_test_support.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/scaled_field.hpp"
#include "texgen/procedural/solid.hpp"
#include "texgen/surfaces/mesh/generators.hpp"
#include "texgen/surfaces/preview/projection/choice.hpp"
#include "texgen/surfaces/preview/render.hpp"
#include "texgen/surfaces/texturing/textured_mesh.hpp"

namespace texgen::surfaces {
namespace {

using testing::pixel;

struct Comparison {
  double rms = 0.0;     ///< albedo, baked vs direct, over pixels both hit (all channels)
  double spread = 0.0;  ///< standard deviation of the direct albedo's red channel
};

/// A torus scaled by `scale` and moved by `offset`, textured by `texgen mesh`'s pipeline
/// (atlas, marble baked through its unit object frame), then rendered from its maps and in
/// direct mode with the field rebuilt from the manifest.
Comparison direct_against_baked(double scale, const glm::dvec3& offset) {
  RawMesh raw = make_torus(48, 24, 1.0, 0.4);
  for (glm::dvec3& p : raw.positions) p = p * scale + offset;
  SurfaceMesh mesh = build_surface_mesh(raw);
  mesh.has_uvs = false;
  const ObjectFrame frame = unit_object_frame(mesh);
  const core::ScaledField baked_field(procedural::make_solid("marble", {}, {}), frame.origin,
                                      frame.scale);
  TexturedMeshOptions options;
  options.bake.size = 512;
  options.atlas.map_size = 512;
  TexturedMesh textured =
      texture_mesh(std::move(mesh), baked_field, options, 0, core::Progress::silent());
  nlohmann::json& manifest = textured.bake.set.manifest;
  manifest["object_frame"] = baked_field.frame();

  const PreviewMaps maps(textured.bake.set);
  const PreviewScene scene(textured.mesh);
  const std::unique_ptr<core::Field> field =
      direct_field(manifest, projection_frame(manifest, textured.mesh, true, 0.0));
  PreviewSurface baked;
  baked.maps = &maps;
  PreviewSurface direct;
  direct.field = field.get();
  RenderSettings settings;
  settings.width = settings.height = 256;
  settings.aovs.albedo = true;
  const Camera camera =
      frame_bounding_sphere(scene.bounding_center(), scene.bounding_radius(), 1.0, 20.0, 35.0);
  const LightRig rig = studio_lights(scene.bounding_center(), scene.bounding_radius(),
                                     glm::normalize(camera.eye - camera.target));
  const PreviewFrame a = render_preview(scene, baked, rig, camera, settings);
  const PreviewFrame b = render_preview(scene, direct, rig, camera, settings);
  double sum = 0.0, red = 0.0, red2 = 0.0;
  int count = 0;
  for (int y = 0; y < settings.height; ++y) {
    for (int x = 0; x < settings.width; ++x) {
      const glm::dvec3 pa = pixel(a.albedo, x, y), pb = pixel(b.albedo, x, y);
      if (pa == glm::dvec3(0.0) || pb == glm::dvec3(0.0)) continue;  // a miss
      const glm::dvec3 d = pa - pb;
      sum += glm::dot(d, d) / 3.0;
      red += pb.x;
      red2 += pb.x * pb.x;
      ++count;
    }
  }
  EXPECT_GT(count, 2000) << "the torus fills the view";
  const double mean = red / count;
  return {std::sqrt(sum / count), std::sqrt(std::max(0.0, red2 / count - mean * mean))};
}

TEST(DirectPlacement, DirectAgreesWithBakedAtAnyScaleAndPosition) {
  const Comparison unit = direct_against_baked(1.0, glm::dvec3(0.0));
  // The unit torus at the origin is the yardstick: 0.016 RMS at 256 px (0.032 at 128 px:
  // what remains is the MIP box filter against the field's band-limited octaves, so it
  // halves with the footprint; the bench chart's 0.0035..0.0049 is the bunny's colour at
  // 512 px). Before the fix the field ignored the object frame and a mesh 150 units across
  // showed one flat colour (RMS ~0.11 on the bunny).
  EXPECT_LT(unit.rms, 0.03);
  EXPECT_GT(unit.spread, 0.03) << "the marble varies over the torus";
  struct Case {
    double scale;
    glm::dvec3 offset;
  };
  // 150 units at y = 21 is the mesh of the issue; the others scale it by 1e-3 and 1e3.
  for (const Case& c : {Case{150.0 / 2.8, {0.009, 21.45, 0.007}}, Case{1e-3, {2e-3, 21e-3, -1e-3}},
                        Case{1e3, {2e3, 21e3, -1e3}}}) {
    const Comparison moved = direct_against_baked(c.scale, c.offset);
    EXPECT_LE(moved.rms, 1.25 * unit.rms + 1e-4)
        << "scale " << c.scale << ": direct and baked albedo disagree (unit mesh: " << unit.rms
        << ")";
    EXPECT_NEAR(moved.spread, unit.spread, 0.25 * unit.spread)
        << "scale " << c.scale << ": direct mode shows the pattern, not a flat colour";
  }
}

TEST(DirectPlacement, SetsWithoutAnObjectFrameArePlacedLikeTexgenMesh) {
  RawMesh raw = make_torus(24, 12, 1.0, 0.4);
  for (glm::dvec3& p : raw.positions) p = p * 75.0 + glm::dvec3(0.0, 21.0, 0.0);
  const SurfaceMesh mesh = build_surface_mesh(raw);
  const nlohmann::json solid_set = {{"generator", "solid:marble"}, {"extent", 1.0}};
  const ObjectFrame frame = projection_frame(solid_set, mesh, true, 0.0);
  const ObjectFrame expected = unit_object_frame(mesh);
  EXPECT_EQ(frame.origin, expected.origin);
  EXPECT_EQ(frame.scale, expected.scale);
  EXPECT_NEAR(frame.scale, 1.0 / (2.8 * 75.0), 1e-9);
  EXPECT_EQ(projection_frame(solid_set, mesh, true, 0.5).scale, 0.5) << "--texture-scale";
  nlohmann::json recorded = solid_set;
  recorded["object_frame"] = {{"origin", {1.0, 2.0, 3.0}}, {"scale", 0.25}};
  EXPECT_EQ(projection_frame(recorded, mesh, true, 0.0).scale, 0.25);
  EXPECT_EQ(projection_frame(recorded, mesh, true, 0.0).origin, glm::dvec3(1.0, 2.0, 3.0));
  EXPECT_EQ(projection_frame(recorded, mesh, false, 0.0).scale, expected.scale)
      << "built-in shapes ignore the recorded frame";
  recorded["object_frame"]["scale"] = -1.0;
  EXPECT_THROW(projection_frame(recorded, mesh, true, 0.0), core::Error);
}

}  // namespace
}  // namespace texgen::surfaces
