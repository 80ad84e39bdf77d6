#pragma once
/// \file
/// The surface material of the Phong preview renderer.

#include <string>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

namespace texgen::surfaces {

/// Which specular lobe: Phong (r.v)^a, the default, or Blinn-Phong (n.h)^a.
enum class SpecularModel { phong, blinn_phong };

/// Phong coefficients, linear RGB. With a texture set (or a field in direct mode) ka and kd
/// are multiplied by the basecolor at the hit; ks is not.
struct Material {
  glm::vec3 ka{1.0f};       ///< ambient reflectance, >= 0; default 1
  glm::vec3 kd{1.0f};       ///< diffuse reflectance, >= 0; default 1
  glm::vec3 ks{0.2f};       ///< specular reflectance, >= 0; default 0.2
  double shininess = 32.0;  ///< Phong exponent alpha, 0..10000; default 32
  SpecularModel model = SpecularModel::phong;
  /// Weight of the environment map seen in the mirror direction, 0..1 (0 = off); it is
  /// multiplied by ks and added after the Phong sum. Default 0.
  double reflectivity = 0.0;
};

/// The material stored in a texture set manifest under "material" ({"ka", "kd", "ks",
/// "shininess", "model": "phong"|"blinn-phong", "reflectivity"}; numbers or [r,g,b]),
/// defaults for what is missing. Throws core::Error for unknown keys or bad values.
Material material_from_manifest(const nlohmann::json& manifest, const std::string& context);

}  // namespace texgen::surfaces
