#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "texgen/core/error.hpp"
#include "texgen/surfaces/preview/camera.hpp"

namespace texgen::surfaces {

Camera frame_bounding_sphere(const glm::dvec3& center, double radius, double aspect,
                             double azimuth_degrees, double elevation_degrees, double fill) {
  if (!(radius > 0.0) || !(aspect > 0.0) || !(fill > 0.0 && fill <= 1.0)) {
    throw core::Error("automatic framing",
                      "needs a radius > 0, an aspect > 0 and a fill in (0, 1]");
  }
  Camera camera;
  const double to_radians = std::numbers::pi / 180.0;
  const double azimuth = azimuth_degrees * to_radians;
  const double elevation = elevation_degrees * to_radians;
  const glm::dvec3 toward_camera(std::sin(azimuth) * std::cos(elevation), std::sin(elevation),
                                 std::cos(azimuth) * std::cos(elevation));
  // The sphere must fit the narrower field of view with `fill` of it.
  const double half_vertical = 0.5 * camera.vertical_fov_degrees * to_radians;
  const double half_horizontal = std::atan(std::tan(half_vertical) * aspect);
  const double half_angle = std::min(half_vertical, half_horizontal);
  const double distance = radius / std::sin(std::atan(std::tan(half_angle) * fill));
  camera.target = center;
  camera.eye = center + toward_camera * distance;
  camera.up = {0.0, 1.0, 0.0};
  return camera;
}

}  // namespace texgen::surfaces
