#pragma once
/// \file
/// Lights of the Phong preview renderer and the JSON light files that describe them
/// (format in docs/preview.md). Colours are linear RGB, positions object units.

#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

namespace texgen::surfaces {

/// What a light is; see Light for the fields each kind uses.
enum class LightKind {
  ambient,      ///< only La: adds ka * La everywhere, no direction, never shadowed
  point,        ///< at `position`, attenuated, shadowed
  directional,  ///< from infinitely far along -`direction` (position w = 0), att = 1
  spot,         ///< a point light limited to a cone around `direction`
  area,         ///< a rectangle `position` +- edge_u/2 +- edge_v/2, soft shadows
};

/// One light of the Phong model (shared/design.md): its contribution at a surface point is
/// att * spot * (ka La + kd Ld max(n.l, 0) + ks Ls max(r.v, 0)^shininess), the diffuse and
/// specular parts only where the light is not occluded.
struct Light {
  std::string name;  ///< for messages, e.g. "key"
  LightKind kind = LightKind::point;
  glm::dvec3 position{0.0};              ///< point, spot, area (centre); object units
  glm::dvec3 direction{0.0, -1.0, 0.0};  ///< directional, spot, area: where light travels
  glm::vec3 ambient{0.0f};               ///< La, linear RGB >= 0; default 0
  glm::vec3 diffuse{1.0f};               ///< Ld, linear RGB >= 0; default 1
  glm::vec3 specular{1.0f};              ///< Ls, linear RGB >= 0; default 1
  double kc = 1.0;                       ///< constant attenuation >= 0; default 1
  double kl = 0.0;                       ///< linear attenuation >= 0, per object unit; 0
  double kq = 0.0;                       ///< quadratic attenuation >= 0, per unit^2; 0
  double cutoff_degrees = 45.0;          ///< spot: half-angle of the cone, (0, 90]; 45
  double exponent = 0.0;                 ///< spot: falloff exponent e >= 0; default 0
  glm::dvec3 edge_u{1.0, 0.0, 0.0};      ///< area: first edge of the rectangle
  glm::dvec3 edge_v{0.0, 0.0, 1.0};      ///< area: second edge of the rectangle
  int samples = 4;                       ///< area: samples per edge (n x n strata), 1..32
  bool shadows = true;                   ///< cast occlusion rays; default true
};

/// Every light of a scene plus the global ambient La(global).
struct LightRig {
  glm::vec3 global_ambient{0.0f};  ///< La(global), linear RGB >= 0; default 0
  std::vector<Light> lights;
};

/// Parses a light file's JSON (see docs/preview.md): {"global_ambient": [r,g,b],
/// "lights": [{"type": "point", ...}, ...]}. Numbers for colours are broadcast to RGB.
/// `context` names the source in errors. Throws core::Error for unknown keys or types
/// (listing the valid ones), wrong types, out-of-range values, zero-length directions.
LightRig parse_light_rig(const nlohmann::json& json, const std::string& context);

/// Reads and parses a light file. Throws core::Error for an unreadable file or invalid JSON.
LightRig load_light_rig(const std::filesystem::path& path);

/// Default studio lighting for an object with bounding sphere (`center`, `radius`) seen
/// from `view_direction` (unit, from the object towards the camera), y up: a warm key point
/// light above-left-front, a cool dim fill from the right, a rim light behind and above,
/// all without attenuation and with shadows, plus a small global ambient.
LightRig studio_lights(const glm::dvec3& center, double radius, const glm::dvec3& view_direction);

/// The light as JSON in the light-file form (for manifests and round trips).
nlohmann::json to_json(const Light& light);

}  // namespace texgen::surfaces
