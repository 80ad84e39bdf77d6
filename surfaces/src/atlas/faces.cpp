#include "atlas/faces.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace texgen::surfaces::detail {

AtlasFaces collect_atlas_faces(const TriMesh& mesh) {
  AtlasFaces table;
  table.positions.reserve(mesh.n_vertices());
  for (const auto vh : mesh.all_vertices()) {
    const auto& p = mesh.point(vh);
    table.positions.emplace_back(p[0], p[1], p[2]);
  }
  table.faces.resize(mesh.n_faces());
  double edge_sum = 0.0;
  std::size_t edge_count = 0;
  for (const auto fh : mesh.faces()) {  // skips deleted faces
    AtlasFace& face = table.faces[static_cast<std::size_t>(fh.idx())];
    face.present = true;
    std::size_t k = 0;
    for (const auto heh : mesh.fh_range(fh)) {
      if (k == 3) break;  // TriMesh faces are triangles
      face.halfedge[k] = static_cast<std::uint32_t>(heh.idx());
      face.vertex[k] = static_cast<std::uint32_t>(mesh.to_vertex_handle(heh).idx());
      const auto opposite = mesh.opposite_face_handle(heh);
      face.neighbour[k] = opposite.is_valid() ? opposite.idx() : kNoFace;
      ++k;
    }
    const glm::dvec3& a = table.positions[face.vertex[0]];
    const glm::dvec3& b = table.positions[face.vertex[1]];
    const glm::dvec3& c = table.positions[face.vertex[2]];
    face.edge_length = {glm::length(a - c), glm::length(b - a), glm::length(c - b)};
    const glm::dvec3 twice_area = glm::cross(b - a, c - a);
    const double twice = glm::length(twice_area);
    const double longest =
        std::max({face.edge_length[0], face.edge_length[1], face.edge_length[2]});
    face.area = 0.5 * twice;
    face.centroid = (a + b + c) / 3.0;
    face.degenerate = !(twice > kAtlasSliverRatio * longest * longest) || !std::isfinite(twice);
    if (!face.degenerate) face.normal = twice_area / twice;
    for (const double l : face.edge_length) edge_sum += l;
    edge_count += 3;
    ++table.present_faces;
  }
  table.mean_edge_length = edge_count > 0 ? edge_sum / static_cast<double>(edge_count) : 0.0;
  return table;
}

}  // namespace texgen::surfaces::detail
