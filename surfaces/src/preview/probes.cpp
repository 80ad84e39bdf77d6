// Benchmark probes: primary and shadow ray throughput without shading, through the same
// camera, tiles, float ray generation and coherent streams as render_preview.

#include <algorithm>
#include <array>
#include <atomic>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <glm/geometric.hpp>

#include "preview/camera_model.hpp"
#include "preview/fpu.hpp"
#include "preview/primary_rays.hpp"
#include "preview/streams.hpp"
#include "texgen/surfaces/preview/render.hpp"

namespace texgen::surfaces {

namespace {

using namespace render_detail;

/// Traces the primary stream of every tile; `per_tile(rays, context)` sees the traced rays
/// and returns what to count.
template <typename PerTile>
std::size_t for_each_primary_stream(const PreviewScene& scene, const Camera& camera, int width,
                                    int height, int threads, PerTile per_tile) {
  if (width < 1 || height < 1 || threads < 0) {
    throw core::Error("ray probe", "needs width, height >= 1 and threads >= 0");
  }
  const CameraModel model(camera, width, height);
  const FloatPrimaryRays primary(model);
  const TileGrid grid{width, height};
  std::atomic<std::size_t> total{0};
  tbb::task_arena arena(threads == 0 ? tbb::task_arena::automatic : threads);
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, grid.count(), 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          const FlushDenormalsScope flush;
          CoherentContext context;
          alignas(64) std::array<RTCRayHit, kStreamSize> rays;
          std::size_t count = 0;
          for (std::size_t tile = range.begin(); tile != range.end(); ++tile) {
            const int x0 =
                static_cast<int>(tile % static_cast<std::size_t>(grid.columns())) * kTileSize;
            const int y0 =
                static_cast<int>(tile / static_cast<std::size_t>(grid.columns())) * kTileSize;
            const std::size_t n = primary.fill_tile(x0, y0, std::min(kTileSize, width - x0),
                                                    std::min(kTileSize, height - y0), rays.data());
            const std::span<RTCRayHit> stream(rays.data(), n);
            intersect_coherent(scene.data(), context, stream);
            count += per_tile(std::span<const RTCRayHit>(stream), context);
          }
          total.fetch_add(count, std::memory_order_relaxed);
        });
  });
  return total.load();
}

}  // namespace

std::size_t trace_primary_rays(const PreviewScene& scene, const Camera& camera, int width,
                               int height, int threads) {
  return for_each_primary_stream(scene, camera, width, height, threads,
                                 [](std::span<const RTCRayHit> rays, CoherentContext&) {
                                   std::size_t hits = 0;
                                   for (const RTCRayHit& r : rays) hits += is_hit(r) ? 1 : 0;
                                   return hits;
                                 });
}

std::size_t trace_shadow_rays(const PreviewScene& scene, const Camera& camera, int width,
                              int height, const glm::dvec3& light_position, int threads) {
  const SceneData& data = scene.data();
  const glm::vec3 light(light_position);
  const float offset = static_cast<float>(data.ray_offset * 10.0);
  return for_each_primary_stream(
      scene, camera, width, height, threads,
      [&](std::span<const RTCRayHit> rays, CoherentContext& context) {
        alignas(64) std::array<RTCRay, kStreamSize> shadows;
        std::size_t n = 0;
        for (const RTCRayHit& r : rays) {
          if (!is_hit(r)) continue;
          const glm::vec3 direction(r.ray.dir_x, r.ray.dir_y, r.ray.dir_z);
          const glm::vec3 hit =
              glm::vec3(r.ray.org_x, r.ray.org_y, r.ray.org_z) + r.ray.tfar * direction;
          glm::vec3 normal(data.face_normals[r.hit.primID]);
          if (glm::dot(normal, direction) > 0.0f) normal = -normal;
          const glm::vec3 origin = hit + normal * offset;
          // Unnormalised direction to the light: the light sits at t = 1.
          RTCRay& shadow = shadows[n++];
          const glm::vec3 to_light = light - origin;
          shadow.org_x = origin.x;
          shadow.org_y = origin.y;
          shadow.org_z = origin.z;
          shadow.tnear = 0.0f;
          shadow.dir_x = to_light.x;
          shadow.dir_y = to_light.y;
          shadow.dir_z = to_light.z;
          shadow.time = 0.0f;
          shadow.tfar = 1.0f;
          shadow.mask = 0xFFFFFFFFu;
          shadow.id = 0;
          shadow.flags = 0;
        }
        occluded_coherent(data, context, std::span<RTCRay>(shadows.data(), n));
        return n;
      });
}

}  // namespace texgen::surfaces
