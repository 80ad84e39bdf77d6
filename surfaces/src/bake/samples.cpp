#include "bake/samples.hpp"

#include <cmath>

#include <glm/geometric.hpp>

namespace texgen::surfaces::detail {

namespace {

/// Unit interpolated vertex normal, or the face normal when it is zero or not finite
/// (degenerate neighbourhoods, normals never computed).
glm::dvec3 interpolated_normal(const BakeFace& face, const glm::dvec3& b) {
  const glm::dvec3 n =
      b.x * face.vertex_normal[0] + b.y * face.vertex_normal[1] + b.z * face.vertex_normal[2];
  const double length = glm::length(n);
  if (length > 1e-12 && std::isfinite(length)) return n / length;
  return face.face_normal;
}

}  // namespace

core::SurfaceSample texel_sample(const BakeFace& face, TexelKind kind, int i, int j, int size) {
  const Triangle2d& triangle = face.triangle;
  const glm::dvec2 centre(i, j);
  const glm::dvec3 b = kind == TexelKind::covered ? triangle.barycentric(centre)
                                                  : triangle.nearest_barycentric(centre);
  core::SurfaceSample sample;
  sample.position = b.x * face.position[0] + b.y * face.position[1] + b.z * face.position[2];
  const glm::dvec3 normal = interpolated_normal(face, b);
  const ShadingFrame frame = shading_frame(normal, face.tangents);
  sample.normal = frame.normal;
  sample.tangent = frame.tangent;
  sample.bitangent = frame.bitangent;
  if (kind == TexelKind::covered) {
    const double texels = static_cast<double>(size);
    sample.uv = glm::vec2(static_cast<float>((static_cast<double>(i) + 0.5) / texels),
                          static_cast<float>(1.0 - (static_cast<double>(j) + 0.5) / texels));
  } else {
    sample.uv = glm::vec2(b.x * face.uv[0] + b.y * face.uv[1] + b.z * face.uv[2]);
  }
  sample.footprint = face.footprint;
  return sample;
}

}  // namespace texgen::surfaces::detail
