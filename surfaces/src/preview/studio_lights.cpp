// The default studio rig: key, fill and rim around the object, placed relative to the view.

#include <glm/geometric.hpp>

#include "texgen/surfaces/preview/lights.hpp"

namespace texgen::surfaces {

LightRig studio_lights(const glm::dvec3& center, double radius, const glm::dvec3& view_direction) {
  const glm::dvec3 up(0.0, 1.0, 0.0);
  glm::dvec3 toward = glm::normalize(view_direction);
  glm::dvec3 right = glm::cross(up, toward);
  right = glm::length(right) > 1e-9 ? glm::normalize(right) : glm::dvec3(1.0, 0.0, 0.0);
  const double distance = 4.0 * radius;
  LightRig rig;
  rig.global_ambient = glm::vec3(0.04f);

  Light key;
  key.name = "key";
  key.kind = LightKind::point;
  key.position = center + distance * glm::normalize(toward - 0.8 * right + 0.9 * up);
  key.diffuse = {0.95f, 0.88f, 0.78f};
  key.specular = glm::vec3(0.9f);
  key.ambient = glm::vec3(0.0f);
  rig.lights.push_back(key);

  Light fill;
  fill.name = "fill";
  fill.kind = LightKind::directional;
  fill.direction = -glm::normalize(toward + 1.0 * right + 0.1 * up);
  fill.diffuse = {0.25f, 0.29f, 0.35f};
  fill.specular = glm::vec3(0.1f);
  rig.lights.push_back(fill);

  Light rim;
  rim.name = "rim";
  rim.kind = LightKind::point;
  rim.position = center + distance * glm::normalize(-toward + 0.3 * right + 1.0 * up);
  rim.diffuse = glm::vec3(0.5f);
  rim.specular = glm::vec3(0.6f);
  rig.lights.push_back(rim);
  return rig;
}

}  // namespace texgen::surfaces
