#include "texgen/surfaces/mesh/surface_mesh.hpp"

#include <array>
#include <string>
#include <vector>

#include "mesh/library_messages.hpp"
#include "mesh/polygon_splitter.hpp"
#include "texgen/core/error.hpp"

namespace texgen::surfaces {

namespace {

using VertexHandle = TriMesh::VertexHandle;

// The face's corners with cyclically repeated neighbours (a, b, b, c) collapsed.
std::vector<std::uint32_t> distinct_neighbour_corners(std::span<const std::uint32_t> face) {
  std::vector<std::uint32_t> kept;  // positions in `face`
  for (std::uint32_t k = 0; k < face.size(); ++k) {
    if (kept.empty() || face[kept.back()] != face[k]) kept.push_back(k);
  }
  while (kept.size() > 1 && face[kept.back()] == face[kept.front()]) kept.pop_back();
  return kept;
}

void set_corner_uvs(TriMesh& mesh, TriMesh::FaceHandle fh, const std::array<VertexHandle, 3>& v,
                    const std::array<glm::dvec2, 3>& uv) {
  for (const auto heh : mesh.fh_range(fh)) {
    const VertexHandle to = mesh.to_vertex_handle(heh);
    const std::size_t k = to == v[0] ? 0 : to == v[1] ? 1 : 2;
    mesh.set_texcoord2D(heh, TriMesh::TexCoord2D(uv[k].x, uv[k].y));
  }
}

}  // namespace

SurfaceMesh build_surface_mesh(const RawMesh& raw) {
  detail::LibraryMessageCapture quiet;  // add_face() reports refused faces on omerr
  SurfaceMesh out;
  out.source = raw.source;
  out.format = raw.format;
  out.has_uvs = raw.has_uvs();
  out.build.input_polygons = raw.face_count();
  TriMesh& mesh = out.mesh;
  const std::size_t n_vertices = raw.positions.size();
  mesh.reserve(n_vertices, 3 * n_vertices, raw.corner_count());
  for (const glm::dvec3& p : raw.positions) mesh.add_vertex(TriMesh::Point(p.x, p.y, p.z));

  detail::PolygonSplitter splitter(raw);
  std::vector<glm::dvec3> polygon;
  std::vector<std::uint32_t> polygon_vertices;
  for (std::size_t f = 0; f < raw.face_count(); ++f) {
    const auto face = raw.face(f);
    const auto uvs = raw.face_uvs(f);
    for (const std::uint32_t v : face) {
      if (v >= n_vertices) {
        throw core::Error(raw.source, "face " + std::to_string(f) + " uses vertex " +
                                          std::to_string(v) + " but there are only " +
                                          std::to_string(n_vertices) + " vertices");
      }
    }
    const std::vector<std::uint32_t> corners = distinct_neighbour_corners(face);
    if (corners.size() < 3) {
      ++out.build.dropped_repeated_vertex_faces;
      continue;
    }
    polygon.clear();
    polygon_vertices.clear();
    for (const std::uint32_t k : corners) {
      polygon.push_back(raw.positions[face[k]]);
      polygon_vertices.push_back(face[k]);
    }
    for (const auto& tri : splitter.split(polygon_vertices, polygon)) {
      std::array<VertexHandle, 3> v;
      std::array<glm::dvec2, 3> uv{};
      for (std::size_t i = 0; i < 3; ++i) {
        const std::uint32_t k = corners[tri[i]];
        v[i] = VertexHandle(static_cast<int>(face[k]));
        if (!uvs.empty()) uv[i] = uvs[k];
      }
      if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
        ++out.build.dropped_repeated_vertex_faces;
        continue;
      }
      auto fh = mesh.add_face(v[0], v[1], v[2]);
      if (!fh.is_valid()) {
        // OpenMesh cannot hold it (non-manifold edge or vertex, or against the
        // neighbours' orientation): keep the triangle on its own vertex copies.
        for (auto& vh : v) vh = mesh.add_vertex(TriMesh::Point(mesh.point(vh)));
        fh = mesh.add_face(v[0], v[1], v[2]);
        ++out.build.non_manifold_faces;
      }
      if (out.has_uvs) set_corner_uvs(mesh, fh, v, uv);
      ++out.build.triangles;
    }
  }
  mesh.update_normals();
  return out;
}

RawMesh to_raw_mesh(const SurfaceMesh& surface) {
  const TriMesh& mesh = surface.mesh;
  RawMesh raw;
  raw.source = surface.source;
  raw.format = surface.format;
  raw.positions.reserve(mesh.n_vertices());
  for (const auto vh : mesh.all_vertices()) {
    const auto& p = mesh.point(vh);
    raw.positions.emplace_back(p[0], p[1], p[2]);
  }
  raw.corner_vertices.reserve(3 * mesh.n_faces());
  raw.face_starts.reserve(mesh.n_faces() + 1);
  std::array<std::uint32_t, 3> v{};
  std::array<glm::dvec2, 3> uv{};
  for (const auto fh : mesh.faces()) {  // skips deleted faces
    std::size_t i = 0;
    for (const auto heh : mesh.fh_range(fh)) {
      v[i] = static_cast<std::uint32_t>(mesh.to_vertex_handle(heh).idx());
      const auto& t = mesh.texcoord2D(heh);
      uv[i] = {t[0], t[1]};
      ++i;
    }
    if (surface.has_uvs) {
      raw.add_face(v, uv);
    } else {
      raw.add_face(v);
    }
  }
  return raw;
}

}  // namespace texgen::surfaces
