// Collapsing short edges where that is legal and harmless.

#include <algorithm>

#include "remesh/operations.hpp"

namespace texgen::surfaces::remesh_detail {

namespace {

TriMesh::Point triangle_normal(const TriMesh::Point& a, const TriMesh::Point& b,
                               const TriMesh::Point& c) {
  return OpenMesh::cross(b - a, c - a);
}

/// Whether moving from_vertex(heh) onto to_vertex(heh) keeps every edge at most `high` long
/// and every surviving face's orientation.
bool collapse_is_harmless(const TriMesh& mesh, TriMesh::HalfedgeHandle heh, double high2) {
  const auto from = mesh.from_vertex_handle(heh);
  const auto to = mesh.to_vertex_handle(heh);
  const TriMesh::Point& target = mesh.point(to);
  for (const auto w : mesh.vv_range(from)) {
    if (w != to && (mesh.point(w) - target).sqrnorm() > high2) return false;
  }
  for (const auto fh : mesh.vf_range(from)) {
    TriMesh::Point p[3];
    bool has_to = false;
    int k = 0;
    for (const auto vh : mesh.fv_range(fh)) {
      if (vh == to) has_to = true;
      p[k++] = mesh.point(vh);
    }
    if (has_to) continue;  // this face disappears
    const TriMesh::Point before = triangle_normal(p[0], p[1], p[2]);
    k = 0;
    for (const auto vh : mesh.fv_range(fh)) {
      if (vh == from) p[k] = target;
      ++k;
    }
    const TriMesh::Point after = triangle_normal(p[0], p[1], p[2]);
    if (!(OpenMesh::dot(before, after) > 0.0)) return false;
  }
  return true;
}

/// Whether the boundary vertex from_vertex(heh) may collapse along the boundary edge of `heh`:
/// it has exactly two boundary neighbours (to_vertex(heh) and one other), and lies within
/// `tolerance` of the chord from that other one to to_vertex(heh) that replaces it.
bool boundary_collapse_keeps_shape(const TriMesh& mesh, TriMesh::HalfedgeHandle heh,
                                   double tolerance) {
  const auto from = mesh.from_vertex_handle(heh);
  const auto to = mesh.to_vertex_handle(heh);
  if (!mesh.is_boundary(mesh.edge_handle(heh))) return false;
  TriMesh::VertexHandle other;
  int boundary_neighbours = 0;
  for (const auto out : mesh.voh_range(from)) {
    if (!mesh.is_boundary(mesh.edge_handle(out))) continue;
    ++boundary_neighbours;
    if (mesh.to_vertex_handle(out) != to) other = mesh.to_vertex_handle(out);
  }
  if (boundary_neighbours != 2 || !other.is_valid()) return false;
  const TriMesh::Point a = mesh.point(other), b = mesh.point(to), p = mesh.point(from);
  const TriMesh::Point ab = b - a;
  const double length2 = ab.sqrnorm();
  const double t = length2 > 0.0 ? std::clamp(OpenMesh::dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + ab * t)).sqrnorm() <= tolerance * tolerance;
}

}  // namespace

std::size_t collapse_short_edges(TriMesh& mesh, double low, double high,
                                 double boundary_tolerance) {
  const double low2 = low * low;
  const double high2 = high * high;
  std::size_t collapses = 0;
  const std::size_t edges = mesh.n_edges();  // collapsing adds none
  for (std::size_t i = 0; i < edges; ++i) {
    const TriMesh::EdgeHandle eh(static_cast<int>(i));
    if (mesh.status(eh).deleted()) continue;
    const auto h0 = mesh.halfedge_handle(eh, 0);
    const auto h1 = mesh.halfedge_handle(eh, 1);
    const auto v0 = mesh.from_vertex_handle(h0);
    const auto v1 = mesh.to_vertex_handle(h0);
    if ((mesh.point(v1) - mesh.point(v0)).sqrnorm() >= low2) continue;
    // A boundary vertex goes only along the boundary, where the boundary keeps its shape.
    for (const auto heh : {h0, h1}) {
      if (mesh.is_boundary(mesh.from_vertex_handle(heh)) &&
          !boundary_collapse_keeps_shape(mesh, heh, boundary_tolerance)) {
        continue;
      }
      if (!mesh.is_collapse_ok(heh) || !collapse_is_harmless(mesh, heh, high2)) continue;
      mesh.collapse(heh);
      ++collapses;
      break;
    }
  }
  return collapses;
}

}  // namespace texgen::surfaces::remesh_detail
