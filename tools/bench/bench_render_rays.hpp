#pragma once
/// \file
/// Ray throughput of the preview renderer's tracing core, through its benchmark probes
/// (trace_primary_rays / trace_shadow_rays): no shading, the same 8x8 coherent streams.

#include <cstddef>
#include <functional>
#include <optional>

#include <glm/vec3.hpp>

#include "texgen/surfaces/preview/camera.hpp"
#include "texgen/surfaces/preview/scene.hpp"

namespace texgen::bench {

/// What was traced and how fast. Mrays/s = rays traced / median wall seconds.
struct RayThroughput {
  int frame_size = 0;            ///< square frame edge in pixels (one primary ray each)
  std::size_t primary_rays = 0;  ///< all of them, hits and misses (every one is traced)
  std::size_t primary_hits = 0;  ///< primary rays that hit the mesh
  std::size_t shadow_rays = 0;   ///< one per primary hit, towards the light
  double primary_mrays_1t = 0.0;
  double primary_mrays_2t = 0.0;
  /// The shadow probe also traces the primary rays; its shadow part takes the median over
  /// rounds of (shadow probe - primary probe) seconds. Empty when that is not positive (the
  /// shadow part drowned in timing noise; use a larger frame).
  std::optional<double> shadow_mrays_1t;
  std::optional<double> shadow_mrays_2t;
};

/// Measures 1- and 2-thread primary and shadow throughput on `scene` seen by `camera` in a
/// `frame_size`^2 frame, the shadow rays aimed at `light_position`. The four probes run
/// interleaved for `repeats` rounds (>= 1) after one warm-up; `after_round` (may be empty)
/// runs after each round.
RayThroughput measure_ray_throughput(const surfaces::PreviewScene& scene,
                                     const surfaces::Camera& camera, int frame_size,
                                     const glm::dvec3& light_position, int repeats,
                                     const std::function<void()>& after_round);

}  // namespace texgen::bench
