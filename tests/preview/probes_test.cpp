// The benchmark probes trace the renderer's own primary rays: their hit count is the
// number of pixels a 1-spp render covers, for any thread count, and the shadow probe
// traces one occlusion ray per primary hit.

#include <gtest/gtest.h>

#include "render_test_support.hpp"
#include "texgen/surfaces/mesh/generators.hpp"
#include "texgen/surfaces/preview/render.hpp"

namespace texgen::surfaces {
namespace {

constexpr int kWidth = 75;  // not a multiple of the tile size
constexpr int kHeight = 60;

struct TorusView {
  PreviewScene scene{build_surface_mesh(make_torus(48, 24))};
  Camera camera = frame_bounding_sphere(scene.bounding_center(), scene.bounding_radius(),
                                        static_cast<double>(kWidth) / kHeight, 10.0, 50.0);
};

std::size_t covered_pixels(const TorusView& view) {
  RenderSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  settings.aovs.depth = true;
  const PreviewFrame frame = render_preview(view.scene, {}, {}, view.camera, settings);
  std::size_t covered = 0;
  for (float t : testing::image_values(frame.depth)) covered += t > 0.0f ? 1 : 0;
  return covered;
}

TEST(RenderProbes, PrimaryHitsAreThePixelsARenderCovers) {
  const TorusView view;
  const std::size_t covered = covered_pixels(view);
  EXPECT_GT(covered, static_cast<std::size_t>(kWidth * kHeight / 10));
  EXPECT_LT(covered, static_cast<std::size_t>(kWidth * kHeight));
  EXPECT_EQ(trace_primary_rays(view.scene, view.camera, kWidth, kHeight, 1), covered);
  EXPECT_EQ(trace_primary_rays(view.scene, view.camera, kWidth, kHeight, 2), covered);
}

TEST(RenderProbes, ShadowProbeTracesOneRayPerPrimaryHit) {
  const TorusView view;
  const std::size_t hits = trace_primary_rays(view.scene, view.camera, kWidth, kHeight, 2);
  const glm::dvec3 light = view.scene.bounding_center() + glm::dvec3(0.0, 3.0, 2.0);
  EXPECT_EQ(trace_shadow_rays(view.scene, view.camera, kWidth, kHeight, light, 2), hits);
}

}  // namespace
}  // namespace texgen::surfaces
