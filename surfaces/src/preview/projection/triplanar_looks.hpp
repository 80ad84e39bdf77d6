#pragma once
// Looks of hits under triplanar projection (projection/triplanar.hpp): three planar lookups
// of the maps, each with its own footprint, blended by |n_a|^k; bump and normal maps become
// surface gradients in the hit's frame before the blend.

#include <array>
#include <span>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "preview/hit.hpp"
#include "preview/surface.hpp"
#include "texgen/surfaces/preview/projection/triplanar.hpp"

namespace texgen::surfaces::render_detail {

/// One axis projection at a hit: its weight, the object-space directions of +u and +v and
/// the projection coordinates with their per-pixel derivatives.
struct AxisProjection {
  double weight = 0.0;
  glm::dvec3 u_axis{1.0, 0.0, 0.0}, v_axis{0.0, 1.0, 0.0};
  glm::dvec2 uv{0.0}, duv_dx{0.0}, duv_dy{0.0};
};

/// The three projections of `point` (weights sum to 1; those below 1e-5 are set to 0 and the
/// others renormalised, so they need no lookups).
std::array<AxisProjection, 3> axis_projections(const TriplanarMapping& mapping,
                                               const SurfacePoint& point);

void looks_from_triplanar(const PreviewSurface& surface, std::span<const SurfacePoint> points,
                          std::span<SurfaceLook> looks);

}  // namespace texgen::surfaces::render_detail
