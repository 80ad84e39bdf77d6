#include "preview/hit.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace texgen::surfaces::render_detail {

namespace {

/// du, dv with dp = dp_du du + dp_dv dv in the least-squares sense (0 when degenerate).
glm::dvec2 uv_step(const FaceTangents& t, const glm::dvec3& dp) {
  const double a = glm::dot(t.dp_du, t.dp_du), b = glm::dot(t.dp_du, t.dp_dv),
               c = glm::dot(t.dp_dv, t.dp_dv);
  const double det = a * c - b * b;
  if (!(std::abs(det) > 1e-300)) return {0.0, 0.0};
  const double pu = glm::dot(t.dp_du, dp), pv = glm::dot(t.dp_dv, dp);
  return {(c * pu - b * pv) / det, (a * pv - b * pu) / det};
}

}  // namespace

SurfacePoint surface_point(const SceneData& data, std::uint32_t triangle, const CameraRay& ray,
                           double embree_t) {
  const std::size_t base = 3 * static_cast<std::size_t>(triangle);
  const glm::dvec3& p0 = data.corner_positions[base];
  const glm::dvec3& p1 = data.corner_positions[base + 1];
  const glm::dvec3& p2 = data.corner_positions[base + 2];
  const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
  const glm::dvec3 pvec = glm::cross(ray.direction, e2);
  const double det = glm::dot(e1, pvec);
  double t = embree_t, b1 = 1.0 / 3.0, b2 = 1.0 / 3.0;
  if (std::abs(det) > 1e-300) {
    const double inverse = 1.0 / det;
    const glm::dvec3 tvec = ray.origin - p0;
    const glm::dvec3 qvec = glm::cross(tvec, e1);
    b1 = glm::dot(tvec, pvec) * inverse;
    b2 = glm::dot(ray.direction, qvec) * inverse;
    t = glm::dot(e2, qvec) * inverse;
  }
  // Embree found this triangle; rounding may put the double test a hair outside it.
  b1 = std::clamp(b1, 0.0, 1.0);
  b2 = std::clamp(b2, 0.0, 1.0 - b1);
  const double b0 = 1.0 - b1 - b2;

  SurfacePoint point;
  point.triangle = triangle;
  point.position = ray.origin + t * ray.direction;
  point.distance = t * glm::length(ray.direction);
  glm::dvec3 ng = data.face_normals[triangle];
  glm::dvec3 n = b0 * glm::dvec3(data.corner_normals[base]) +
                 b1 * glm::dvec3(data.corner_normals[base + 1]) +
                 b2 * glm::dvec3(data.corner_normals[base + 2]);
  const double length = glm::length(n);
  n = length > 1e-12 ? n / length : ng;
  // Two-sided: both normals face the viewer's side of the triangle.
  if (glm::dot(ng, ray.direction) > 0.0) {
    ng = -ng;
    n = -n;
  }
  point.geometric_normal = ng;
  point.normal = n;
  const glm::dvec2 uv0(data.corner_uvs[base]), uv1(data.corner_uvs[base + 1]),
      uv2(data.corner_uvs[base + 2]);
  point.uv = b0 * uv0 + b1 * uv1 + b2 * uv2;

  // Offset rays meet the hit's tangent plane at P + dP (Igehy 1999, transfer step).
  const double d_dot_n = glm::dot(ray.direction, ng);
  if (std::abs(d_dot_n) > 1e-300) {
    point.dp_dx =
        t * (ray.ddirection_dx - ray.direction * (glm::dot(ray.ddirection_dx, ng) / d_dot_n));
    point.dp_dy =
        t * (ray.ddirection_dy - ray.direction * (glm::dot(ray.ddirection_dy, ng) / d_dot_n));
  }
  if (data.has_uvs) {
    const FaceTangents& tangents = data.tangents[triangle];
    point.duv_dx = uv_step(tangents, point.dp_dx);
    point.duv_dy = uv_step(tangents, point.dp_dy);
  }
  return point;
}

}  // namespace texgen::surfaces::render_detail
