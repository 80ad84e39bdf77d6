#pragma once
/// \file
/// The pinhole camera of the preview renderer and automatic framing.

#include <glm/vec3.hpp>

namespace texgen::surfaces {

/// A pinhole camera. Image rows go from the top (y = 0) down; `up` points up in the image.
struct Camera {
  glm::dvec3 eye{0.0, 0.0, 5.0};     ///< centre of projection, object units
  glm::dvec3 target{0.0};            ///< point seen at the image centre
  glm::dvec3 up{0.0, 1.0, 0.0};      ///< not parallel to target - eye
  double vertical_fov_degrees = 30;  ///< full vertical field of view, (0, 180); default 30
};

/// A camera looking at the bounding sphere (`center`, `radius` > 0) from the direction
/// given by `azimuth_degrees` (around +y, 0 = from +z) and `elevation_degrees` (above the
/// xz plane), far enough that the sphere fills `fill` (0, 1] of the smaller image side.
/// `aspect` = width / height > 0. y is up.
Camera frame_bounding_sphere(const glm::dvec3& center, double radius, double aspect,
                             double azimuth_degrees = 20.0, double elevation_degrees = 15.0,
                             double fill = 0.9);

}  // namespace texgen::surfaces
