#include "bake/faces.hpp"

#include <cmath>

#include <glm/geometric.hpp>

namespace texgen::surfaces::detail {

namespace {

/// Twice the signed texel-space area below which a triangle is treated as having no uv area:
/// its barycentrics would not be meaningful.
constexpr double kMinTexelArea2 = 1e-12;

bool finite(const glm::dvec2& v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}
bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

double cross2(const glm::dvec2& a, const glm::dvec2& b) {
  return a.x * b.y - a.y * b.x;
}

BakeFace bake_face(const TriMesh& mesh, TriMesh::FaceHandle fh, double size) {
  BakeFace face;
  int k = 0;
  for (const auto heh : mesh.fh_range(fh)) {
    const auto vh = mesh.to_vertex_handle(heh);
    const auto& p = mesh.point(vh);
    const auto& n = mesh.normal(vh);
    const auto& t = mesh.texcoord2D(heh);
    face.position[k] = glm::dvec3(p[0], p[1], p[2]);
    face.vertex_normal[k] = glm::dvec3(n[0], n[1], n[2]);
    face.uv[k] = glm::dvec2(t[0], t[1]);
    face.texel[k] = glm::dvec2(t[0] * size - 0.5, (1.0 - t[1]) * size - 0.5);
    if (++k == 3) break;
  }
  if (k != 3) return face;  // not a triangle: nothing to bake

  const glm::dvec3 cross3 =
      glm::cross(face.position[1] - face.position[0], face.position[2] - face.position[0]);
  const double area3 = glm::length(cross3);
  if (area3 > 0.0 && std::isfinite(area3)) face.face_normal = cross3 / area3;

  const double texel_area2 = cross2(face.texel[1] - face.texel[0], face.texel[2] - face.texel[0]);
  face.rasterisable = finite(face.texel[0]) && finite(face.texel[1]) && finite(face.texel[2]) &&
                      finite(face.position[0]) && finite(face.position[1]) &&
                      finite(face.position[2]) && std::abs(texel_area2) > kMinTexelArea2;
  if (!face.rasterisable) return face;
  face.triangle = Triangle2d(face.texel);

  face.tangents = triangle_tangents(face.position, face.uv);
  // sqrt(3D area / uv area) / size = sqrt(3D area / texel area): object units per texel.
  const double footprint = std::sqrt(area3 / std::abs(texel_area2));
  face.footprint = std::isfinite(footprint) ? static_cast<float>(footprint) : 0.0f;
  return face;
}

}  // namespace

std::vector<BakeFace> collect_bake_faces(const TriMesh& mesh, int size) {
  std::vector<BakeFace> faces(mesh.n_faces());
  const double texels = static_cast<double>(size);
  for (const auto fh : mesh.all_faces()) {
    if (mesh.status(fh).deleted()) continue;
    faces[static_cast<std::size_t>(fh.idx())] = bake_face(mesh, fh, texels);
  }
  return faces;
}

}  // namespace texgen::surfaces::detail
