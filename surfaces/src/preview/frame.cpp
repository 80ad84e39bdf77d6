// render_preview: 8x8 tiles over TBB; per tile and sample, one coherent primary stream,
// surface looks, one coherent shadow stream, Phong. Each pixel's samples are summed in
// sample order, so the image is the same whatever the thread count or tile schedule.

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "preview/camera_model.hpp"
#include "preview/fpu.hpp"
#include "preview/hit.hpp"
#include "preview/lighting.hpp"
#include "preview/primary_rays.hpp"
#include "preview/sampling.hpp"
#include "preview/streams.hpp"
#include "preview/surface.hpp"
#include "texgen/core/error.hpp"
#include "texgen/surfaces/preview/render.hpp"

namespace texgen::surfaces {

namespace {

using namespace render_detail;

constexpr int kMaxSize = 16384;
constexpr int kMaxSpp = 4096;
constexpr int kTilePixels = kTileSize * kTileSize;

void check_settings(const RenderSettings& settings) {
  if (settings.width < 1 || settings.height < 1 || settings.width > kMaxSize ||
      settings.height > kMaxSize) {
    throw core::Error(
        "preview size " + std::to_string(settings.width) + "x" + std::to_string(settings.height),
        "width and height must be 1..16384 pixels");
  }
  if (settings.spp < 1 || settings.spp > kMaxSpp) {
    throw core::Error("preview samples per pixel " + std::to_string(settings.spp),
                      "must be 1..4096");
  }
  if (settings.threads < 0) {
    throw core::Error("preview threads " + std::to_string(settings.threads),
                      "must be >= 0 (0 = all cores)");
  }
}

void check_surface(const PreviewScene& scene, const PreviewSurface& surface) {
  if (surface.maps != nullptr && surface.field != nullptr) {
    throw core::Error("preview surface",
                      "give either texture maps or a field (direct mode), not both");
  }
  if (surface.maps != nullptr && !scene.has_uvs() && !surface.triplanar) {
    throw core::Error("preview mesh",
                      "has no uvs: use triplanar projection or direct mode, or run `texgen mesh` "
                      "first");
  }
  if (surface.triplanar) {
    const TriplanarMapping& t = *surface.triplanar;
    if (!(t.tiles_per_unit > 0.0) || !std::isfinite(t.tiles_per_unit) || !(t.aspect > 0.0) ||
        !std::isfinite(t.aspect) || !(t.sharpness >= 1.0) || !(t.sharpness <= 64.0)) {
      throw core::Error(
          "preview triplanar mapping",
          "tiles per unit and aspect must be finite and > 0 and sharpness in [1, 64]");
    }
  }
  if (!std::isfinite(surface.bump_scale)) {
    throw core::Error("preview bump scale", "must be a finite number");
  }
}

/// The output images, allocated once (pixels left uninitialised: every tile writes all of
/// its pixels) and filled in place by the tiles; null planes were not asked for.
struct FramePlanes {
  OIIO::ImageBuf color_image, normal_image, uv_image, depth_image, albedo_image;
  float *color = nullptr, *normal = nullptr, *uv = nullptr, *depth = nullptr, *albedo = nullptr;
  explicit FramePlanes(const RenderSettings& s) {
    color = allocate(color_image, s, 3);
    if (s.aovs.normal) normal = allocate(normal_image, s, 3);
    if (s.aovs.uv) uv = allocate(uv_image, s, 3);
    if (s.aovs.depth) depth = allocate(depth_image, s, 1);
    if (s.aovs.albedo) albedo = allocate(albedo_image, s, 3);
  }

 private:
  static float* allocate(OIIO::ImageBuf& image, const RenderSettings& s, int channels) {
    image.reset(OIIO::ImageSpec(s.width, s.height, channels, OIIO::TypeDesc::FLOAT),
                OIIO::InitializePixels::No);
    return static_cast<float*>(image.localpixels());
  }
};

void store3(float* plane, std::size_t pixel, const glm::dvec3& value) {
  if (plane == nullptr) return;
  plane[3 * pixel + 0] = static_cast<float>(value.x);
  plane[3 * pixel + 1] = static_cast<float>(value.y);
  plane[3 * pixel + 2] = static_cast<float>(value.z);
}

/// Everything one worker reuses from tile to tile (no allocation per tile once warm).
struct TileScratch {
  CoherentContext context;
  alignas(64) std::array<RTCRayHit, kTilePixels> rays;
  std::array<glm::dvec2, kTilePixels> image_points;  ///< where each ray crosses the image
  std::array<int, kTilePixels> ray_pixel;            ///< local pixel of each ray
  std::vector<SurfacePoint> points;
  std::vector<int> point_pixel;
  std::vector<std::uint64_t> seeds;
  std::vector<SurfaceLook> looks;
  std::vector<glm::dvec3> colors;
  LookScratch look;
  LightingScratch lighting;
};

struct RenderJob {
  const SceneData& data;
  const PreviewSurface& surface;
  const LightRig& lights;
  const CameraModel& camera;
  const FloatPrimaryRays& primary_rays;
  const RenderSettings& settings;
  FramePlanes& planes;
  std::atomic<std::size_t> primary{0};
  std::atomic<std::size_t> shadow{0};
};

glm::dvec3 background(const RenderJob& job, const glm::dvec2& image_point) {
  if (job.surface.environment != nullptr) {
    const CameraRay ray = job.camera.ray(image_point.x, image_point.y);
    return glm::clamp(environment_color(*job.surface.environment, glm::normalize(ray.direction)),
                      glm::dvec3(0.0), glm::dvec3(1.0));
  }
  return glm::dvec3(job.settings.background);
}

void render_tile(RenderJob& job, const TileGrid& grid, std::size_t tile, TileScratch& s) {
  const int x0 = static_cast<int>(tile % static_cast<std::size_t>(grid.columns())) * kTileSize;
  const int y0 = static_cast<int>(tile / static_cast<std::size_t>(grid.columns())) * kTileSize;
  const int tile_w = std::min(kTileSize, grid.width - x0);
  const int tile_h = std::min(kTileSize, grid.height - y0);
  const int spp = job.settings.spp;
  // Supersampled footprints shrink with the sample spacing.
  const double footprint_scale = 1.0 / std::sqrt(static_cast<double>(spp));
  glm::dvec3 sums[kTilePixels];
  std::fill(std::begin(sums), std::end(sums), glm::dvec3(0.0));
  std::size_t shadow_rays = 0;
  const auto pixel_index = [&](int local) {
    return static_cast<std::size_t>(y0 + local / kTileSize) * static_cast<std::size_t>(grid.width) +
           static_cast<std::size_t>(x0 + local % kTileSize);
  };

  for (int sample = 0; sample < spp; ++sample) {
    std::size_t ray_count = 0;
    for (int j = 0; j < tile_h; ++j) {
      for (int i = 0; i < tile_w; ++i) {
        const std::uint64_t pixel_id =
            static_cast<std::uint64_t>(y0 + j) * static_cast<std::uint64_t>(grid.width) +
            static_cast<std::uint64_t>(x0 + i);
        // One sample sits at the pixel centre: no jitter to hash.
        const glm::dvec2 offset =
            spp == 1 ? glm::dvec2(0.5)
                     : stratified(sample, spp,
                                  hash_unit2(pixel_id, static_cast<std::uint64_t>(sample), 0x5eed));
        const glm::dvec2 image_point(x0 + i + offset.x, y0 + j + offset.y);
        job.primary_rays.set(static_cast<float>(image_point.x), static_cast<float>(image_point.y),
                             s.rays[ray_count]);
        s.image_points[ray_count] = image_point;
        s.ray_pixel[ray_count] = j * kTileSize + i;
        ++ray_count;
      }
    }
    intersect_coherent(job.data, s.context, std::span<RTCRayHit>(s.rays.data(), ray_count));

    s.points.clear();
    s.point_pixel.clear();
    s.seeds.clear();
    for (std::size_t r = 0; r < ray_count; ++r) {
      const int local = s.ray_pixel[r];
      if (!is_hit(s.rays[r])) {
        sums[local] += background(job, s.image_points[r]);
        if (sample == 0) {
          const std::size_t pixel = pixel_index(local);
          store3(job.planes.normal, pixel, glm::dvec3(0.0));
          store3(job.planes.uv, pixel, glm::dvec3(0.0));
          store3(job.planes.albedo, pixel, glm::dvec3(0.0));
          if (job.planes.depth != nullptr) job.planes.depth[pixel] = 0.0f;
        }
        continue;
      }
      // The double-precision ray (and its differentials) only where the surface needs it.
      CameraRay ray = job.camera.ray(s.image_points[r].x, s.image_points[r].y);
      ray.ddirection_dx *= footprint_scale;
      ray.ddirection_dy *= footprint_scale;
      s.points.push_back(surface_point(job.data, s.rays[r].hit.primID, ray,
                                       static_cast<double>(s.rays[r].ray.tfar)));
      s.point_pixel.push_back(local);
      s.seeds.push_back(mix64(pixel_index(local)) ^ static_cast<std::uint64_t>(sample));
    }
    s.looks.resize(s.points.size());
    s.colors.resize(s.points.size());
    surface_looks(job.data, job.surface, s.points, s.looks, s.look);
    shadow_rays += light_points(job.data, job.surface, job.lights, job.camera.eye(), s.points,
                                s.looks, s.seeds, s.colors, s.lighting);
    for (std::size_t p = 0; p < s.points.size(); ++p) {
      const int local = s.point_pixel[p];
      sums[local] += s.colors[p];
      if (sample != 0) continue;
      const std::size_t pixel = pixel_index(local);
      store3(job.planes.normal, pixel, s.looks[p].normal);
      store3(job.planes.uv, pixel, glm::dvec3(s.points[p].uv, 0.0));
      store3(job.planes.albedo, pixel, s.looks[p].albedo);
      if (job.planes.depth != nullptr)
        job.planes.depth[pixel] = static_cast<float>(s.points[p].distance);
    }
  }
  for (int j = 0; j < tile_h; ++j) {
    for (int i = 0; i < tile_w; ++i) {
      store3(job.planes.color, pixel_index(j * kTileSize + i),
             sums[j * kTileSize + i] / static_cast<double>(spp));
    }
  }
  job.primary.fetch_add(static_cast<std::size_t>(tile_w * tile_h * spp), std::memory_order_relaxed);
  job.shadow.fetch_add(shadow_rays, std::memory_order_relaxed);
}

}  // namespace

std::size_t tile_count(const RenderSettings& settings) {
  return TileGrid{settings.width, settings.height}.count();
}

PreviewFrame render_preview(const PreviewScene& scene, const PreviewSurface& surface,
                            const LightRig& lights, const Camera& camera,
                            const RenderSettings& settings, core::Progress& progress) {
  check_settings(settings);
  check_surface(scene, surface);
  const CameraModel camera_model(camera, settings.width, settings.height);
  const auto start = std::chrono::steady_clock::now();
  const FloatPrimaryRays primary_rays(camera_model);
  FramePlanes planes(settings);
  RenderJob job{scene.data(), surface, lights, camera_model, primary_rays, settings, planes};
  const TileGrid grid{settings.width, settings.height};
  tbb::task_arena arena(settings.threads == 0 ? tbb::task_arena::automatic : settings.threads);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, grid.count(), 1),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                        const FlushDenormalsScope flush;
                        thread_local TileScratch scratch;
                        for (std::size_t tile = range.begin(); tile != range.end(); ++tile) {
                          render_tile(job, grid, tile, scratch);
                          progress.advance(1);
                        }
                      });
  });
  PreviewFrame frame;
  frame.color = std::move(planes.color_image);
  frame.normal = std::move(planes.normal_image);
  frame.uv = std::move(planes.uv_image);
  frame.depth = std::move(planes.depth_image);
  frame.albedo = std::move(planes.albedo_image);
  frame.stats.primary_rays = job.primary.load();
  frame.stats.shadow_rays = job.shadow.load();
  frame.stats.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return frame;
}

void check_lights_outside(const PreviewScene& scene, const LightRig& lights) {
  for (const Light& light : lights.lights) {
    if (light.kind != LightKind::point && light.kind != LightKind::spot &&
        light.kind != LightKind::area) {
      continue;
    }
    if (scene.encloses(light.position)) {
      const glm::dvec3& p = light.position;
      throw core::Error("light \"" + light.name + "\" at (" + std::to_string(p.x) + ", " +
                            std::to_string(p.y) + ", " + std::to_string(p.z) + ")",
                        "is inside the mesh, where it lights nothing; move it outside the "
                        "bounding box " +
                            std::to_string(scene.bounds_min().x) + ".." +
                            std::to_string(scene.bounds_max().x) + " (x)");
    }
  }
}

}  // namespace texgen::surfaces
