#pragma once
// A ray hit turned into a shading point: barycentrics recomputed in double from the
// triangle's corners (so results do not depend on Embree's float kernels or SIMD width),
// interpolated normal and uv, and the ray-differential footprint (Igehy 1999).

#include <cstdint>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "preview/scene_data.hpp"

namespace texgen::surfaces::render_detail {

/// A camera ray: origin, unnormalised direction D, and dD/dx, dD/dy per image pixel.
struct CameraRay {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0.0, 0.0, -1.0};
  glm::dvec3 ddirection_dx{0.0};
  glm::dvec3 ddirection_dy{0.0};
};

struct SurfacePoint {
  std::uint32_t triangle = 0;
  glm::dvec3 position{0.0};
  glm::dvec3 geometric_normal{0.0, 0.0, 1.0};  ///< unit, facing the ray origin
  glm::dvec3 normal{0.0, 0.0, 1.0};            ///< unit interpolated normal, same side
  glm::dvec2 uv{0.0};
  double distance = 0.0;                ///< |position - origin|
  glm::dvec3 dp_dx{0.0}, dp_dy{0.0};    ///< footprint on the surface per pixel step
  glm::dvec2 duv_dx{0.0}, duv_dy{0.0};  ///< the same in uv
};

/// The shading point of `ray` on `triangle`. `embree_t` (in units of the direction) is
/// used only when the double-precision test is degenerate (ray in the triangle's plane).
SurfacePoint surface_point(const SceneData& data, std::uint32_t triangle, const CameraRay& ray,
                           double embree_t);

}  // namespace texgen::surfaces::render_detail
