#pragma once
// What a hit looks like before lighting: its albedo and its shading normal, from the texture
// set maps (basecolor, bump from the height map, or the normal map) or from a field
// evaluated at the hit in direct mode, filtered by the hit's ray-differential footprint.

#include <span>
#include <vector>

#include "preview/hit.hpp"
#include "preview/scene_data.hpp"
#include "texgen/surfaces/preview/render.hpp"

namespace texgen::surfaces::render_detail {

struct SurfaceLook {
  glm::dvec3 albedo{1.0};
  glm::dvec3 normal{0.0, 0.0, 1.0};  ///< unit shading normal
};

/// Blinn (1978) bump: n' = normalize(n - grad_s h), grad_s h the surface gradient of the
/// height built from its uv derivatives (dh/du, dh/dv, object units per uv unit) and the
/// face's dp/du, dp/dv. Equal to normalize(N + h_u (n x P_v) + h_v (P_u x n)) / J with
/// J = n . (P_u x P_v), so mirrored uvs need no special case. Returns n when J ~ 0.
glm::dvec3 bump_normal(const glm::dvec3& n, const FaceTangents& tangents, double dh_du,
                       double dh_dv);

/// Bump from an object-space height gradient g (direct mode): normalize(n - (g - n (n.g))).
glm::dvec3 bump_normal_from_gradient(const glm::dvec3& n, const glm::dvec3& gradient);

/// The looks of `points` (all hits) under `surface`. Direct mode evaluates the field once
/// for the whole span; `scratch` holds its buffers between calls.
struct LookScratch {
  std::vector<core::SurfaceSample> samples;
  std::vector<core::FieldSample> values;
};
void surface_looks(const SceneData& data, const PreviewSurface& surface,
                   std::span<const SurfacePoint> points, std::span<SurfaceLook> looks,
                   LookScratch& scratch);

}  // namespace texgen::surfaces::render_detail
