#pragma once
// The Phong model of shared/design.md, per light sample:
//   att * spot * (ka La + visible * (kd Ld max(n.l, 0) + ks Ls max(r.v, 0)^alpha))
// with r = reflect(-l about n) = 2 (n.l) n - l, or (n.h)^alpha for Blinn-Phong. As in
// OpenGL's fixed-function lighting the specular term is 0 where n.l <= 0 (no highlights on
// the unlit side). The caller sums, adds ka La(global), and clamps each channel to [0, 1].

#include <glm/vec3.hpp>

#include "texgen/surfaces/preview/lights.hpp"
#include "texgen/surfaces/preview/material.hpp"

namespace texgen::surfaces::render_detail {

/// One light sample seen from a shading point.
struct LightSample {
  glm::dvec3 to_light{0.0, 0.0, 1.0};  ///< unit l
  double distance = 0.0;               ///< to the sample, object units (inf: directional)
  double factor = 1.0;                 ///< att * spot * sample weight
};

/// Distance attenuation 1 / (kc + kl d + kq d^2) of a point, spot or area light.
double attenuation(const Light& light, double distance);

/// Spot factor max(cos phi, 0)^e inside the cut-off cone, 0 outside; 1 for non-spot lights.
/// `to_light` is the unit vector from the surface to the light.
double spot_factor(const Light& light, const glm::dvec3& to_light);

/// The two parts of one light sample's Phong term (before att * spot): the ambient part
/// ka * albedo * La and the direct part kd * albedo * Ld * max(n.l, 0) + ks * Ls * spec.
struct PhongTerms {
  glm::dvec3 ambient{0.0};
  glm::dvec3 direct{0.0};
};
PhongTerms phong_terms(const Material& material, const glm::dvec3& albedo, const glm::dvec3& n,
                       const glm::dvec3& v, const glm::dvec3& l, const Light& light);

}  // namespace texgen::surfaces::render_detail
