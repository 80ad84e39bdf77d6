#include "texgen/surfaces/mesh/tangent_frame.hpp"

#include <cmath>

#include <glm/geometric.hpp>

namespace texgen::surfaces {

namespace {

constexpr double kMinUvArea = 1e-20;

// Any unit vector perpendicular to unit `n` (Duff et al. 2017 branchless basis).
glm::dvec3 any_perpendicular(const glm::dvec3& n) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double b = n.x * n.y * a;
  return {1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x};
}

}  // namespace

FaceTangents triangle_tangents(const glm::dvec3 p[3], const glm::dvec2 uv[3]) {
  const glm::dvec3 e1 = p[1] - p[0];
  const glm::dvec3 e2 = p[2] - p[0];
  const glm::dvec2 d1 = uv[1] - uv[0];
  const glm::dvec2 d2 = uv[2] - uv[0];
  const double det = d1.x * d2.y - d2.x * d1.y;
  FaceTangents t;
  if (!(std::abs(det) > kMinUvArea)) {
    glm::dvec3 n = glm::cross(e1, e2);
    const double len = glm::length(n);
    n = len > 0.0 ? n / len : glm::dvec3(0.0, 0.0, 1.0);
    t.dp_du = any_perpendicular(n);
    t.dp_dv = glm::cross(n, t.dp_du);
    t.handedness = 1.0f;
    t.degenerate_uvs = true;
    return t;
  }
  const double r = 1.0 / det;
  t.dp_du = (e1 * d2.y - e2 * d1.y) * r;
  t.dp_dv = (e2 * d1.x - e1 * d2.x) * r;
  // Mirrored when (dp_du x dp_dv) points against the geometric normal.
  t.handedness = glm::dot(glm::cross(t.dp_du, t.dp_dv), glm::cross(e1, e2)) < 0.0 ? -1.0f : 1.0f;
  return t;
}

FaceTangents face_tangents(const TriMesh& mesh, TriMesh::FaceHandle fh) {
  glm::dvec3 p[3];
  glm::dvec2 uv[3];
  int k = 0;
  for (const auto heh : mesh.fh_range(fh)) {
    const auto& q = mesh.point(mesh.to_vertex_handle(heh));
    const auto& t = mesh.texcoord2D(heh);
    p[k] = glm::dvec3(q[0], q[1], q[2]);
    uv[k] = glm::dvec2(t[0], t[1]);
    if (++k == 3) break;
  }
  return triangle_tangents(p, uv);
}

ShadingFrame shading_frame(const glm::dvec3& n, const FaceTangents& t) {
  glm::dvec3 tangent = t.dp_du - n * glm::dot(n, t.dp_du);
  const double len = glm::length(tangent);
  tangent = len > 1e-12 * (glm::length(t.dp_du) + 1e-300) ? tangent / len : any_perpendicular(n);
  const glm::dvec3 bitangent = static_cast<double>(t.handedness) * glm::cross(n, tangent);
  return {glm::vec3(tangent), glm::vec3(bitangent), glm::vec3(n)};
}

}  // namespace texgen::surfaces
