#pragma once
/// \file
/// Carrying tangent vectors between nearby tangent planes: the minimal rotation that takes
/// one unit normal onto another (the discrete Levi-Civita transport along a short edge).

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace texgen::surfaces {

/// `v` rotated by the smallest rotation taking unit normal `from` onto unit normal `to`
/// (Rodrigues). For opposite normals (no unique rotation) returns `v` minus its component
/// along `to`.
inline glm::dvec3 transport_tangent(const glm::dvec3& v, const glm::dvec3& from,
                                    const glm::dvec3& to) {
  const double c = glm::dot(from, to);
  if (c <= -1.0 + 1e-12) return v - to * glm::dot(v, to);
  const glm::dvec3 k = glm::cross(from, to);
  return v * c + glm::cross(k, v) + k * (glm::dot(k, v) / (1.0 + c));
}

/// A unit vector perpendicular to unit `n`, chosen deterministically (the axis least
/// aligned with n, projected).
inline glm::dvec3 any_perpendicular(const glm::dvec3& n) {
  const glm::dvec3 a = std::abs(n.x) <= std::abs(n.y) && std::abs(n.x) <= std::abs(n.z)
                           ? glm::dvec3(1.0, 0.0, 0.0)
                           : (std::abs(n.y) <= std::abs(n.z) ? glm::dvec3(0.0, 1.0, 0.0)
                                                             : glm::dvec3(0.0, 0.0, 1.0));
  return glm::normalize(a - n * glm::dot(a, n));
}

}  // namespace texgen::surfaces
