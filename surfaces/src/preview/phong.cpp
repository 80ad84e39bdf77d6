#include "preview/phong.hpp"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace texgen::surfaces::render_detail {

double attenuation(const Light& light, double distance) {
  if (light.kind == LightKind::directional || light.kind == LightKind::ambient) return 1.0;
  return 1.0 / (light.kc + light.kl * distance + light.kq * distance * distance);
}

double spot_factor(const Light& light, const glm::dvec3& to_light) {
  if (light.kind != LightKind::spot) return 1.0;
  const double cos_phi = glm::dot(-to_light, light.direction);
  const double cos_cutoff = std::cos(light.cutoff_degrees * std::numbers::pi / 180.0);
  if (cos_phi < cos_cutoff) return 0.0;
  return std::pow(std::max(cos_phi, 0.0), light.exponent);
}

PhongTerms phong_terms(const Material& material, const glm::dvec3& albedo, const glm::dvec3& n,
                       const glm::dvec3& v, const glm::dvec3& l, const Light& light) {
  PhongTerms terms;
  terms.ambient = glm::dvec3(material.ka) * albedo * glm::dvec3(light.ambient);
  const double n_dot_l = glm::dot(n, l);
  if (!(n_dot_l > 0.0)) return terms;
  double specular = 0.0;
  if (material.model == SpecularModel::phong) {
    const glm::dvec3 r = 2.0 * n_dot_l * n - l;
    specular = std::pow(std::max(glm::dot(r, v), 0.0), material.shininess);
  } else {
    const glm::dvec3 h = l + v;
    const double length = glm::length(h);
    specular =
        length > 0.0 ? std::pow(std::max(glm::dot(n, h / length), 0.0), material.shininess) : 0.0;
  }
  terms.direct = glm::dvec3(material.kd) * albedo * glm::dvec3(light.diffuse) * n_dot_l +
                 glm::dvec3(material.ks) * glm::dvec3(light.specular) * specular;
  return terms;
}

}  // namespace texgen::surfaces::render_detail
