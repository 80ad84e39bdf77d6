#pragma once
// The pinhole camera as the tracer uses it: unnormalised ray directions and their
// per-pixel derivatives (for ray differentials), image rows from the top.

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "preview/hit.hpp"
#include "texgen/core/error.hpp"
#include "texgen/surfaces/preview/camera.hpp"

namespace texgen::surfaces::render_detail {

class CameraModel {
 public:
  /// Throws core::Error for eye == target, up parallel to the view or fov outside (0, 180).
  CameraModel(const Camera& camera, int width, int height) : width_(width), height_(height) {
    const glm::dvec3 view = camera.target - camera.eye;
    if (!(glm::length(view) > 0.0) || !std::isfinite(glm::length(view))) {
      throw core::Error("preview camera", "the eye must differ from the target (both finite)");
    }
    if (!(camera.vertical_fov_degrees > 0.0 && camera.vertical_fov_degrees < 180.0)) {
      throw core::Error("preview camera", "the vertical field of view must be in (0, 180) degrees");
    }
    forward_ = glm::normalize(view);
    glm::dvec3 right = glm::cross(forward_, camera.up);
    if (!(glm::length(right) > 1e-12 * glm::length(camera.up))) {
      throw core::Error("preview camera", "'up' must not be parallel to the view direction");
    }
    const double tan_half = std::tan(0.5 * camera.vertical_fov_degrees * std::numbers::pi / 180.0);
    const double aspect = static_cast<double>(width) / height;
    right = glm::normalize(right);
    up_ = glm::cross(right, forward_) * tan_half;
    right_ = right * (tan_half * aspect);
    eye_ = camera.eye;
  }

  /// The ray through image point (x, y) in pixels (0..width, 0..height from the top left).
  CameraRay ray(double x, double y) const {
    CameraRay ray;
    ray.origin = eye_;
    const double a = 2.0 * x / width_ - 1.0;
    const double b = 1.0 - 2.0 * y / height_;
    ray.direction = forward_ + a * right_ + b * up_;
    ray.ddirection_dx = right_ * (2.0 / width_);
    ray.ddirection_dy = up_ * (-2.0 / height_);
    return ray;
  }

  const glm::dvec3& eye() const { return eye_; }
  /// The unnormalised direction through image point (0, 0), the top-left corner.
  glm::dvec3 corner_direction() const { return forward_ - right_ + up_; }
  /// How the direction changes per pixel along x (right) and y (down).
  glm::dvec3 direction_step_x() const { return right_ * (2.0 / width_); }
  glm::dvec3 direction_step_y() const { return up_ * (-2.0 / height_); }

 private:
  int width_, height_;
  glm::dvec3 eye_{0.0}, forward_{0.0, 0.0, -1.0}, right_{1.0, 0.0, 0.0}, up_{0.0, 1.0, 0.0};
};

/// Image tiles of kTileSize x kTileSize pixels, row-major.
constexpr int kTileSize = 8;
struct TileGrid {
  int width, height;
  int columns() const { return (width + kTileSize - 1) / kTileSize; }
  int rows() const { return (height + kTileSize - 1) / kTileSize; }
  std::size_t count() const {
    return static_cast<std::size_t>(columns()) * static_cast<std::size_t>(rows());
  }
};

}  // namespace texgen::surfaces::render_detail
