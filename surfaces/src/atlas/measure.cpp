// measure_atlas(): the atlas figures of any uv layout, charts found from uv continuity.

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "atlas/metrics.hpp"
#include "mesh/union_find.hpp"
#include "texgen/core/error.hpp"
#include "texgen/surfaces/atlas/uv_atlas.hpp"

namespace texgen::surfaces {

namespace {

using detail::StretchSum;

glm::dvec2 uv_of(const TriMesh& mesh, TriMesh::HalfedgeHandle heh) {
  const auto& t = mesh.texcoord2D(heh);
  return {t[0], t[1]};
}

glm::dvec3 point_of(const TriMesh& mesh, TriMesh::VertexHandle vh) {
  const auto& p = mesh.point(vh);
  return {p[0], p[1], p[2]};
}

// True when the two faces of the edge of `heh` give both its ends the same uvs.
bool uv_continuous(const TriMesh& mesh, TriMesh::HalfedgeHandle heh) {
  const auto opp = mesh.opposite_halfedge_handle(heh);
  // heh ends at b inside its face; opp ends at a inside the other face.
  return uv_of(mesh, heh) == uv_of(mesh, mesh.prev_halfedge_handle(opp)) &&
         uv_of(mesh, opp) == uv_of(mesh, mesh.prev_halfedge_handle(heh));
}

}  // namespace

AtlasReport measure_atlas(const SurfaceMesh& surface, int map_size) {
  const TriMesh& mesh = surface.mesh;
  const std::string subject = surface.source.empty() ? "uv atlas" : surface.source;
  if (map_size < 1) {
    throw core::Error(subject, "map size " + std::to_string(map_size) + " must be >= 1 texel");
  }
  if (!surface.has_uvs) throw core::Error(subject, "the mesh has no uvs to measure");
  const std::size_t n_faces = mesh.n_faces();
  detail::UnionFind pieces(n_faces);
  std::vector<double> twice_area(n_faces, 0.0);
  std::vector<bool> present(n_faces, false);
  StretchSum stretch;
  double seam_length = 0.0;  // counted once per edge, from its lower-index face
  std::size_t triangles = 0;
  for (const auto fh : mesh.faces()) {
    const auto f = static_cast<std::size_t>(fh.idx());
    present[f] = true;
    ++triangles;
    glm::dvec3 p[3];
    glm::dvec2 uv[3];
    std::size_t k = 0;
    for (const auto heh : mesh.fh_range(fh)) {
      if (k == 3) break;
      p[k] = point_of(mesh, mesh.to_vertex_handle(heh));
      uv[k] = uv_of(mesh, heh);
      ++k;
      const auto other = mesh.opposite_face_handle(heh);
      if (!other.is_valid()) continue;
      if (uv_continuous(mesh, heh)) {
        pieces.unite(static_cast<std::uint32_t>(f), static_cast<std::uint32_t>(other.idx()));
      } else if (static_cast<std::size_t>(other.idx()) > f) {
        seam_length += glm::length(point_of(mesh, mesh.to_vertex_handle(heh)) -
                                   point_of(mesh, mesh.from_vertex_handle(heh)));
      }
    }
    twice_area[f] =
        (uv[1].x - uv[0].x) * (uv[2].y - uv[0].y) - (uv[2].x - uv[0].x) * (uv[1].y - uv[0].y);
    stretch.add(p, uv);
  }
  if (triangles == 0) throw core::Error(subject, "the mesh has no faces to measure");

  std::vector<double> chart_area(n_faces, 0.0);
  AtlasReport report;
  for (std::size_t f = 0; f < n_faces; ++f) {
    if (!present[f]) continue;
    const std::uint32_t root = pieces.find(static_cast<std::uint32_t>(f));
    if (root == f) ++report.charts;
    chart_area[root] += twice_area[f];
  }
  for (std::size_t f = 0; f < n_faces; ++f) {
    if (!present[f]) continue;
    const double orientation =
        chart_area[pieces.find(static_cast<std::uint32_t>(f))] < 0.0 ? -1.0 : 1.0;
    if (!(orientation * twice_area[f] > 0.0)) ++report.flipped_triangles;
  }
  report.triangles = triangles;
  report.l2_stretch = stretch.l2_stretch();
  report.packing_efficiency = stretch.area_uv();
  report.seam_length = stretch.area_3d() > 0.0 ? seam_length / std::sqrt(stretch.area_3d()) : 0.0;
  report.map_size = map_size;
  report.texels_per_unit =
      stretch.area_3d() > 0.0 ? map_size * std::sqrt(stretch.area_uv() / stretch.area_3d()) : 0.0;
  return report;
}

}  // namespace texgen::surfaces
