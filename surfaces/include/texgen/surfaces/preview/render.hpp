#pragma once
/// \file
/// The Phong preview renderer: a PreviewScene, a surface (texture set maps, or a solid
/// field evaluated at every hit in direct mode), lights and a camera in; linear RGB image
/// and optional AOVs out. Tiles of 8x8 pixels are traced as coherent Embree ray streams over
/// TBB; output is bit-identical whatever the thread count.

#include <cstddef>
#include <optional>

#include <OpenImageIO/imagebuf.h>
#include <glm/vec3.hpp>

#include "texgen/core/field.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/surfaces/preview/camera.hpp"
#include "texgen/surfaces/preview/lights.hpp"
#include "texgen/surfaces/preview/maps.hpp"
#include "texgen/surfaces/preview/material.hpp"
#include "texgen/surfaces/preview/projection/triplanar.hpp"
#include "texgen/surfaces/preview/scene.hpp"

namespace texgen::surfaces {

/// Where the shading normal comes from.
enum class NormalSource {
  geometric,   ///< interpolated vertex normals only
  bump,        ///< Blinn 1978 perturbation by the height gradient (default)
  normal_map,  ///< the tangent-space normal map (OpenGL convention, tangent_frame.hpp basis)
};

/// What the surface looks like. With neither maps nor field it is plain white.
struct PreviewSurface {
  /// Sampled at the hit's uv (needs a mesh with uvs), or projected when `triplanar` is set.
  const PreviewMaps* maps = nullptr;
  /// Direct mode: evaluated at the hit position (object units; place it on the object with
  /// direct_field() / core::ScaledField, as `texgen mesh` does).
  const core::Field* field = nullptr;
  /// Set: the maps are projected along x, y, z and blended (projection/triplanar.hpp)
  /// instead of sampled at uvs, so the mesh needs none.
  std::optional<TriplanarMapping> triplanar;
  Material material;
  NormalSource normals = NormalSource::bump;
  double bump_scale = 1.0;  ///< multiplies the height (object units) for bump; default 1
  /// Optional lat-long environment: background and mirror reflection (Material::reflectivity).
  const PreviewEnvironment* environment = nullptr;
};

/// Extra images beside the colour (all linear float).
struct PreviewAovs {
  bool normal = false;  ///< shading normal, object space, components in [-1, 1]; 0 on misses
  bool uv = false;      ///< texture coordinates (u, v, 0); 0 on misses
  bool depth = false;   ///< distance from the eye along the ray, object units; 0 on misses
  bool albedo = false;  ///< basecolor (linear RGB) at the hit; 0 on misses
  bool any() const { return normal || uv || depth || albedo; }
};

/// How the image is made.
struct RenderSettings {
  int width = 512;   ///< pixels, 1..16384; default 512
  int height = 512;  ///< pixels, 1..16384; default 512
  /// Samples per pixel, 1..4096: stratified on a ceil(sqrt(spp))-wide grid with jitter from
  /// a hash of pixel and sample index (no shared RNG), box-filtered. Default 1 (pixel centre).
  int spp = 1;
  int threads = 0;  ///< worker threads, 0 = all cores
  PreviewAovs aovs;
  glm::vec3 background{0.02f};  ///< linear RGB where rays miss (without environment)
};

/// Counts of one render.
struct RenderStats {
  std::size_t primary_rays = 0;
  std::size_t shadow_rays = 0;
  double seconds = 0.0;  ///< wall time of the trace and shading
};

/// A rendered frame: float ImageBufs of settings' size, origin top-left. AOVs not asked for
/// stay uninitialised. The AOVs come from the first sample of each pixel (no averaging of
/// normals or depths across edges), the colour from all samples.
struct PreviewFrame {
  OIIO::ImageBuf color;  ///< 3 channels, linear RGB, each clamped to [0, 1] before averaging
  OIIO::ImageBuf normal;
  OIIO::ImageBuf uv;
  OIIO::ImageBuf depth;  ///< 1 channel
  OIIO::ImageBuf albedo;
  RenderStats stats;
};

/// Renders `scene` as seen by `camera`. `progress` advances by one unit per 8x8 tile (give
/// it a total of tile_count(settings)). Throws core::Error for image sizes outside
/// 1..16384, spp outside 1..4096, threads < 0, a bad camera (eye == target, up parallel to
/// the view, fov outside (0, 180)), maps given for a scene without uvs and without triplanar
/// projection, a triplanar mapping with tiles_per_unit <= 0 or sharpness outside 1..64, or a
/// surface with both maps and a field.
PreviewFrame render_preview(const PreviewScene& scene, const PreviewSurface& surface,
                            const LightRig& lights, const Camera& camera,
                            const RenderSettings& settings,
                            core::Progress& progress = core::Progress::silent());

/// Number of 8x8 tiles of an image of the settings' size.
std::size_t tile_count(const RenderSettings& settings);

/// Throws core::Error (naming the light) when a point, spot or area light lies inside the
/// closed mesh of `scene` (PreviewScene::encloses), where it could light nothing.
void check_lights_outside(const PreviewScene& scene, const LightRig& lights);

/// Benchmark probe: traces the primary rays of one sample per pixel (8x8 coherent streams,
/// `threads` workers, 0 = all) and returns how many hit. No shading.
std::size_t trace_primary_rays(const PreviewScene& scene, const Camera& camera, int width,
                               int height, int threads);

/// Benchmark probe: for every primary hit, one occlusion ray towards `light_position`;
/// returns how many shadow rays were traced (the count of primary hits).
std::size_t trace_shadow_rays(const PreviewScene& scene, const Camera& camera, int width,
                              int height, const glm::dvec3& light_position, int threads);

}  // namespace texgen::surfaces
