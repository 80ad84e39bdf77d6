#pragma once
// Primary rays for Embree, made in float from the camera's corner direction and per-pixel
// steps (a few float multiplies and adds per ray, no FMA), written straight into a reused RTCRayHit
// array. The double-precision CameraRay of a pixel is made only where it is needed (hits,
// environment).

#include <cstddef>
#include <limits>

#include <embree3/rtcore.h>

#include "preview/camera_model.hpp"

namespace texgen::surfaces::render_detail {

class FloatPrimaryRays {
 public:
  explicit FloatPrimaryRays(const CameraModel& camera)
      : eye_(camera.eye()),
        corner_(camera.corner_direction()),
        step_x_(camera.direction_step_x()),
        step_y_(camera.direction_step_y()) {}

  /// Writes the ray through image point (x, y) (pixels from the top left) into `ray_hit`,
  /// ready for rtcIntersect: tnear 0, tfar infinite, no hit yet.
  void set(float x, float y, RTCRayHit& ray_hit) const {
    RTCRay& ray = ray_hit.ray;
    ray.org_x = eye_.x;
    ray.org_y = eye_.y;
    ray.org_z = eye_.z;
    ray.tnear = 0.0f;
    ray.dir_x = corner_.x + x * step_x_.x + y * step_y_.x;
    ray.dir_y = corner_.y + x * step_x_.y + y * step_y_.y;
    ray.dir_z = corner_.z + x * step_x_.z + y * step_y_.z;
    ray.time = 0.0f;
    ray.tfar = std::numeric_limits<float>::infinity();
    ray.mask = 0xFFFFFFFFu;
    ray.id = 0;
    ray.flags = 0;
    ray_hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    ray_hit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  }

  /// The rays through the pixel centres of the tile at (x0, y0) of `width` x `height`
  /// pixels, row by row, into `out` (room for width * height). Returns the count.
  std::size_t fill_tile(int x0, int y0, int width, int height, RTCRayHit* out) const {
    std::size_t n = 0;
    for (int j = 0; j < height; ++j) {
      const float y = static_cast<float>(y0 + j) + 0.5f;
      for (int i = 0; i < width; ++i) set(static_cast<float>(x0 + i) + 0.5f, y, out[n++]);
    }
    return n;
  }

 private:
  glm::vec3 eye_, corner_, step_x_, step_y_;
};

}  // namespace texgen::surfaces::render_detail
