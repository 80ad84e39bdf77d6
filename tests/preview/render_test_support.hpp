#pragma once
// Helpers for the preview renderer tests: small scenes, the camera's pixel rays computed
// independently of the renderer, and pixel access.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "texgen/core/texture_set.hpp"
#include "texgen/surfaces/preview/render.hpp"

namespace texgen::surfaces::testing {

/// The ray through the centre of pixel (x, y) of a pinhole camera (image rows from the top).
struct PixelRay {
  glm::dvec3 origin;
  glm::dvec3 direction;  ///< unit
};
inline PixelRay pixel_ray(const Camera& camera, int width, int height, int x, int y) {
  const glm::dvec3 forward = glm::normalize(camera.target - camera.eye);
  const glm::dvec3 right = glm::normalize(glm::cross(forward, camera.up));
  const glm::dvec3 up = glm::cross(right, forward);
  const double t = std::tan(camera.vertical_fov_degrees * std::numbers::pi / 360.0);
  const double aspect = static_cast<double>(width) / height;
  const double a = (2.0 * (x + 0.5) / width - 1.0) * t * aspect;
  const double b = (1.0 - 2.0 * (y + 0.5) / height) * t;
  return {camera.eye, glm::normalize(forward + a * right + b * up)};
}

/// Pixel (x, y) of a float image as a vector of its first 3 channels (or 1).
inline glm::dvec3 pixel(const OIIO::ImageBuf& image, int x, int y) {
  float values[4] = {0, 0, 0, 0};
  image.getpixel(x, y, values, std::min(image.nchannels(), 4));
  return {values[0], values[1], values[2]};
}

/// A camera on +z looking straight down at the origin (the plane z = 0), y up.
inline Camera top_camera(double height = 3.0, double fov = 40.0) {
  Camera camera;
  camera.eye = {0.0, 0.0, height};
  camera.target = {0.0, 0.0, 0.0};
  camera.up = {0.0, 1.0, 0.0};
  camera.vertical_fov_degrees = fov;
  return camera;
}

/// Where the pixel ray meets z = 0.
inline glm::dvec3 hit_on_plane(const PixelRay& ray) {
  const double t = -ray.origin.z / ray.direction.z;
  return ray.origin + t * ray.direction;
}

/// A texture set of `size` x `size` texels whose maps are given per texel centre uv
/// (origin bottom-left): colour(u, v), height(u, v), normal(u, v).
template <typename Color, typename Height, typename Normal>
core::TextureSet make_set(int size, Color color, Height height, Normal normal) {
  core::TextureSet set;
  set.basecolor.reset(OIIO::ImageSpec(size, size, 3, OIIO::TypeDesc::FLOAT));
  set.height.reset(OIIO::ImageSpec(size, size, 1, OIIO::TypeDesc::FLOAT));
  set.normal.reset(OIIO::ImageSpec(size, size, 3, OIIO::TypeDesc::FLOAT));
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double u = (x + 0.5) / size, v = 1.0 - (y + 0.5) / size;
      const glm::dvec3 c = color(u, v), n = normal(u, v);
      const float rgb[3] = {static_cast<float>(c.x), static_cast<float>(c.y),
                            static_cast<float>(c.z)};
      const float h = static_cast<float>(height(u, v));
      const float xyz[3] = {static_cast<float>(n.x), static_cast<float>(n.y),
                            static_cast<float>(n.z)};
      set.basecolor.setpixel(x, y, rgb);
      set.height.setpixel(x, y, &h);
      set.normal.setpixel(x, y, xyz);
    }
  }
  return set;
}

/// A flat grey set: colour `grey`, height 0, normals +Z.
inline core::TextureSet flat_set(int size = 16, double grey = 0.5) {
  return make_set(
      size, [grey](double, double) { return glm::dvec3(grey); }, [](double, double) { return 0.0; },
      [](double, double) { return glm::dvec3(0.0, 0.0, 1.0); });
}

/// One light of `kind` with the given Phong colours and no ambient.
inline Light make_light(LightKind kind, double ld, double ls) {
  Light light;
  light.kind = kind;
  light.name = "test";
  light.ambient = glm::vec3(0.0f);
  light.diffuse = glm::vec3(static_cast<float>(ld));
  light.specular = glm::vec3(static_cast<float>(ls));
  return light;
}

/// Every value of a float image, channels interleaved.
inline std::vector<float> image_values(const OIIO::ImageBuf& image) {
  std::vector<float> out(image.roi().npixels() * static_cast<std::size_t>(image.nchannels()));
  image.get_pixels(image.roi(), OIIO::TypeDesc::FLOAT, out.data());
  return out;
}

/// An image file read as float (8-bit files give their encoded values in [0, 1]); an
/// uninitialised ImageBuf when the file cannot be read.
inline OIIO::ImageBuf read_float_image(const std::filesystem::path& path) {
  OIIO::ImageBuf image(path.string());
  if (!image.read(0, 0, true, OIIO::TypeDesc::FLOAT)) return {};
  return image;
}

/// The value below which `fraction` (0..1) of `values` lie (nearest rank); 0 when empty.
inline double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  const auto rank =
      static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(values.size())));
  const std::size_t index = std::min(values.size() - 1, rank == 0 ? 0 : rank - 1);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(index),
                   values.end());
  return values[index];
}

}  // namespace texgen::surfaces::testing
