// Benchmark probes: primary and shadow ray throughput without shading, through the same
// camera, tiles and coherent streams as render_preview.

#include <atomic>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <glm/geometric.hpp>

#include "render_camera_model.hpp"
#include "render_fpu.hpp"
#include "render_streams.hpp"
#include "texgen/surfaces/preview_render.hpp"

namespace texgen::surfaces {

namespace {

using namespace render_detail;

/// Traces the primary stream of every tile; `per_tile(rays)` sees the traced rays and
/// returns what to count.
template <typename PerTile>
std::size_t for_each_primary_stream(const PreviewScene& scene, const Camera& camera, int width,
                                    int height, int threads, PerTile per_tile) {
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.threads = threads;
  if (width < 1 || height < 1 || threads < 0) {
    throw core::Error("ray probe", "needs width, height >= 1 and threads >= 0");
  }
  const CameraModel model(camera, width, height);
  const TileGrid grid{width, height};
  std::atomic<std::size_t> total{0};
  tbb::task_arena arena(threads == 0 ? tbb::task_arena::automatic : threads);
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, grid.count(), 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          const FlushDenormalsScope flush;
          std::vector<RTCRayHit> rays;
          std::size_t count = 0;
          for (std::size_t tile = range.begin(); tile != range.end(); ++tile) {
            const int x0 =
                static_cast<int>(tile % static_cast<std::size_t>(grid.columns())) * kTileSize;
            const int y0 =
                static_cast<int>(tile / static_cast<std::size_t>(grid.columns())) * kTileSize;
            rays.clear();
            for (int y = y0; y < std::min(y0 + kTileSize, height); ++y) {
              for (int x = x0; x < std::min(x0 + kTileSize, width); ++x) {
                const CameraRay ray = model.ray(x + 0.5, y + 0.5);
                rays.push_back(make_ray_hit(ray.origin, ray.direction));
              }
            }
            intersect_coherent(scene.data(), rays);
            count += per_tile(rays);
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
                                 [](const std::vector<RTCRayHit>& rays) {
                                   std::size_t hits = 0;
                                   for (const RTCRayHit& r : rays) hits += is_hit(r) ? 1 : 0;
                                   return hits;
                                 });
}

std::size_t trace_shadow_rays(const PreviewScene& scene, const Camera& camera, int width,
                              int height, const glm::dvec3& light_position, int threads) {
  const SceneData& data = scene.data();
  return for_each_primary_stream(
      scene, camera, width, height, threads, [&](const std::vector<RTCRayHit>& rays) {
        thread_local std::vector<RTCRay> shadows;
        shadows.clear();
        for (const RTCRayHit& r : rays) {
          if (!is_hit(r)) continue;
          const glm::dvec3 hit =
              glm::dvec3(r.ray.org_x, r.ray.org_y, r.ray.org_z) +
              static_cast<double>(r.ray.tfar) * glm::dvec3(r.ray.dir_x, r.ray.dir_y, r.ray.dir_z);
          glm::dvec3 n = data.face_normals[r.hit.primID];
          if (glm::dot(n, glm::dvec3(r.ray.dir_x, r.ray.dir_y, r.ray.dir_z)) > 0.0) n = -n;
          const glm::dvec3 origin = hit + n * (data.ray_offset * 10.0);
          const glm::dvec3 to_light = light_position - origin;
          const double distance = glm::length(to_light);
          shadows.push_back(make_ray(origin, to_light / distance, 0.0, distance));
        }
        occluded_coherent(data, shadows);
        return shadows.size();
      });
}

}  // namespace texgen::surfaces
