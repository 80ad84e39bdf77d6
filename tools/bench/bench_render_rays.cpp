// Primary and shadow ray throughput at 1 and 2 threads, measured in interleaved rounds so a
// drifting machine load hits all four probes alike.

#include "bench_render_rays.hpp"

#include <chrono>
#include <vector>

#include "bench_render_scenes.hpp"
#include "bench_timing.hpp"
#include "texgen/surfaces/preview/render.hpp"

namespace texgen::bench {
namespace {

/// Mrays/s of `rays` traced in `seconds`; empty unless seconds > 0.
std::optional<double> mrays_per_second(std::size_t rays, double seconds) {
  if (!(seconds > 0.0)) return std::nullopt;
  return static_cast<double>(rays) / seconds * 1e-6;
}

}  // namespace

RayThroughput measure_ray_throughput(const surfaces::PreviewScene& scene,
                                     const surfaces::Camera& camera, int frame_size,
                                     const glm::dvec3& light_position, int repeats,
                                     const std::function<void()>& after_round) {
  using clock = std::chrono::steady_clock;
  RayThroughput out;
  out.frame_size = frame_size;
  out.primary_rays = static_cast<std::size_t>(frame_size) * static_cast<std::size_t>(frame_size);

  const auto primary = [&](int threads) {
    const std::size_t hits =
        surfaces::trace_primary_rays(scene, camera, frame_size, frame_size, threads);
    do_not_optimize(hits);
    out.primary_hits = hits;
  };
  const auto shadow = [&](int threads) {
    const std::size_t rays =
        surfaces::trace_shadow_rays(scene, camera, frame_size, frame_size, light_position, threads);
    do_not_optimize(rays);
    out.shadow_rays = rays;
  };
  const auto seconds_of = [](const std::function<void()>& work) {
    const auto start = clock::now();
    work();
    clobber_memory();
    return std::chrono::duration<double>(clock::now() - start).count();
  };

  for (const int threads : {1, kBenchThreads}) {
    primary(threads);
    shadow(threads);
  }
  // Per thread count: primary times, and shadow-minus-primary times of the same round.
  std::vector<double> primary_1t, primary_2t, shadow_part_1t, shadow_part_2t;
  for (int round = 0; round < repeats; ++round) {
    const double p1 = seconds_of([&] { primary(1); });
    const double s1 = seconds_of([&] { shadow(1); });
    const double p2 = seconds_of([&] { primary(kBenchThreads); });
    const double s2 = seconds_of([&] { shadow(kBenchThreads); });
    primary_1t.push_back(p1);
    primary_2t.push_back(p2);
    shadow_part_1t.push_back(s1 - p1);
    shadow_part_2t.push_back(s2 - p2);
    if (after_round) after_round();
  }
  out.primary_mrays_1t = mrays_per_second(out.primary_rays, median(primary_1t)).value_or(0.0);
  out.primary_mrays_2t = mrays_per_second(out.primary_rays, median(primary_2t)).value_or(0.0);
  out.shadow_mrays_1t = mrays_per_second(out.shadow_rays, median(shadow_part_1t));
  out.shadow_mrays_2t = mrays_per_second(out.shadow_rays, median(shadow_part_2t));
  return out;
}

}  // namespace texgen::bench
