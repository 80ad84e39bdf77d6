#include "io/export_gltf_vertices.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "io/export_common.hpp"
#include "texgen/surfaces/mesh/tangent_frame.hpp"

namespace texgen::surfaces::detail {

namespace {

// The corners of one mesh vertex that become one glTF vertex.
struct CornerGroup {
  glm::dvec2 uv{0.0};
  float handedness = 1.0f;
  glm::dvec3 tangent_sum{0.0};             // from faces with proper uvs
  glm::dvec3 degenerate_tangent_sum{0.0};  // from faces with degenerate uvs
  std::uint32_t output = 0;
};

double triangle_area(const TriMesh& mesh, TriMesh::FaceHandle fh) {
  glm::dvec3 p[3];
  int k = 0;
  for (const auto vh : mesh.fv_range(fh)) {
    const auto& q = mesh.point(vh);
    p[k++] = glm::dvec3(q[0], q[1], q[2]);
  }
  return 0.5 * glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
}

glm::dvec3 unit_or_zero(const glm::dvec3& v) {
  const double length = glm::length(v);
  return length > 0.0 && std::isfinite(length) ? v / length : glm::dvec3(0.0);
}

}  // namespace

GltfVertexArrays split_for_gltf(const SurfaceMesh& surface) {
  const TriMesh& mesh = surface.mesh;
  const bool uvs = surface.has_uvs;
  std::vector<std::vector<CornerGroup>> groups(mesh.n_vertices());
  // Corner -> (vertex, group), in face order, resolved to output indices afterwards.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> corners;
  corners.reserve(3 * mesh.n_faces());
  for (const auto fh : mesh.faces()) {
    FaceTangents face{};
    double weight = 0.0;
    if (uvs) {
      face = face_tangents(mesh, fh);
      weight = triangle_area(mesh, fh);
    }
    const glm::dvec3 weighted_du = weight * unit_or_zero(face.dp_du);
    for (const auto heh : mesh.fh_range(fh)) {
      const auto v = static_cast<std::uint32_t>(mesh.to_vertex_handle(heh).idx());
      const auto& t = mesh.texcoord2D(heh);
      const glm::dvec2 uv = uvs ? glm::dvec2(t[0], t[1]) : glm::dvec2(0.0);
      auto& list = groups[v];
      std::size_t g = 0;
      while (g < list.size() && !(list[g].uv == uv && list[g].handedness == face.handedness)) ++g;
      if (g == list.size()) list.push_back({uv, face.handedness, {}, {}, 0});
      (face.degenerate_uvs ? list[g].degenerate_tangent_sum : list[g].tangent_sum) += weighted_du;
      corners.emplace_back(v, static_cast<std::uint32_t>(g));
    }
  }

  GltfVertexArrays out;
  std::uint32_t next = 0;
  for (const auto vh : mesh.vertices()) {
    const glm::dvec3 n = unit_vertex_normal(mesh, vh);
    const auto& p = mesh.point(vh);
    for (CornerGroup& group : groups[static_cast<std::size_t>(vh.idx())]) {
      group.output = next++;
      for (int i = 0; i < 3; ++i) out.positions.push_back(static_cast<float>(p[i]));
      for (int i = 0; i < 3; ++i) out.normals.push_back(static_cast<float>(n[i]));
      if (!uvs) continue;
      out.uvs.push_back(static_cast<float>(group.uv.x));
      out.uvs.push_back(static_cast<float>(1.0 - group.uv.y));
      FaceTangents mean{};
      mean.dp_du =
          glm::length(group.tangent_sum) > 0.0 ? group.tangent_sum : group.degenerate_tangent_sum;
      mean.handedness = group.handedness;
      const ShadingFrame frame = shading_frame(n, mean);
      // shading_frame() returns float; renormalise so the validator's unit-length test holds.
      const glm::vec3 tangent = glm::normalize(frame.tangent);
      for (int i = 0; i < 3; ++i) out.tangents.push_back(tangent[i]);
      out.tangents.push_back(group.handedness);
    }
  }
  out.indices.reserve(corners.size());
  for (const auto& [v, g] : corners) out.indices.push_back(groups[v][g].output);
  return out;
}

}  // namespace texgen::surfaces::detail
