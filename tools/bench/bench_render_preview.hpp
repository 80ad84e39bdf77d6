#pragma once
/// \file
/// Wall time of a full preview of the textured bench scene: the issue's "1024x1024 preview,
/// 3 shadowed lights, bump, 1 spp, 2 threads".

#include <cstddef>
#include <functional>

#include "bench_render_scenes.hpp"
#include "texgen/surfaces/preview/render.hpp"

namespace texgen::bench {

/// Renders `scene` (studio lights, bump, default material) in a `size`^2 frame with `spp`
/// samples per pixel and kBenchThreads workers, shading with `maps` (baked) or, when null,
/// evaluating scene.field at every hit (direct mode).
surfaces::PreviewFrame render_bench_frame(const TexturedBenchScene& scene,
                                          const surfaces::PreviewMaps* maps, int size, int spp);

/// One timed preview.
struct PreviewTiming {
  int size = 0;
  double seconds = 0.0;  ///< median wall time of render_preview (maps already built)
  std::size_t primary_rays = 0;
  std::size_t shadow_rays = 0;
  surfaces::PreviewFrame frame;  ///< the image of the last run
};

/// Median wall time of render_bench_frame(scene, scene.maps, size, 1) over `repeats` runs
/// after one warm-up; `after_run` (may be empty) runs after each timed run.
PreviewTiming time_preview(const TexturedBenchScene& scene, int size, int repeats,
                           const std::function<void()>& after_run);

}  // namespace texgen::bench
