#pragma once
// Lighting of a batch of shading points: light samples (area lights stratified), their
// occlusion rays traced as one coherent stream (light by light, so neighbouring rays head
// the same way), then the Phong sum per point.

#include <span>
#include <vector>

#include "preview/hit.hpp"
#include "preview/phong.hpp"
#include "preview/scene_data.hpp"
#include "preview/streams.hpp"
#include "preview/surface.hpp"
#include "texgen/surfaces/preview/render.hpp"

namespace texgen::surfaces::render_detail {

/// Buffers reused from batch to batch by one worker.
struct LightingScratch {
  struct Entry {
    std::uint32_t point;  ///< index into the batch
    std::uint32_t light;  ///< index into LightRig::lights
    std::int32_t ray;     ///< index into rays, or -1 (not shadowed / not needed)
    LightSample sample;
  };
  std::vector<Entry> entries;
  std::vector<RTCRay> rays;
  CoherentContext context;
};

/// `seeds[i]` makes point i's area-light jitter (a hash of pixel and sample index).
/// Writes the clamped colour of each point into `colors`; returns the shadow rays traced.
std::size_t light_points(const SceneData& data, const PreviewSurface& surface, const LightRig& rig,
                         const glm::dvec3& eye, std::span<const SurfacePoint> points,
                         std::span<const SurfaceLook> looks, std::span<const std::uint64_t> seeds,
                         std::span<glm::dvec3> colors, LightingScratch& scratch);

/// Environment colour seen along unit direction `d` (lat-long lookup).
glm::dvec3 environment_color(const PreviewEnvironment& environment, const glm::dvec3& d);

}  // namespace texgen::surfaces::render_detail
