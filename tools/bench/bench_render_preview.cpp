// The timed preview of the textured bench scene (and the frame renderer the charts share).

#include "bench_render_preview.hpp"

#include "bench_timing.hpp"

namespace texgen::bench {

surfaces::PreviewFrame render_bench_frame(const TexturedBenchScene& scene,
                                          const surfaces::PreviewMaps* maps, int size, int spp) {
  surfaces::PreviewSurface surface;
  surface.maps = maps;
  surface.field = maps ? nullptr : scene.field.get();
  surface.normals = surfaces::NormalSource::bump;
  surfaces::RenderSettings settings;
  settings.width = size;
  settings.height = size;
  settings.spp = spp;
  settings.threads = kBenchThreads;
  return surfaces::render_preview(*scene.scene, surface, scene.lights, scene.camera, settings);
}

PreviewTiming time_preview(const TexturedBenchScene& scene, int size, int repeats,
                           const std::function<void()>& after_run) {
  PreviewTiming out;
  out.size = size;
  bool warm = false;
  out.seconds = median_seconds(repeats, [&] {
    out.frame = render_bench_frame(scene, scene.maps.get(), size, 1);
    if (warm && after_run) after_run();
    warm = true;
  });
  out.primary_rays = out.frame.stats.primary_rays;
  out.shadow_rays = out.frame.stats.shadow_rays;
  return out;
}

}  // namespace texgen::bench
