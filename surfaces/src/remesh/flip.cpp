// Flipping edges toward regular valences.

#include "remesh/operations.hpp"

namespace texgen::surfaces::remesh_detail {

namespace {

int target_valence(const TriMesh& mesh, TriMesh::VertexHandle vh) {
  return mesh.is_boundary(vh) ? 4 : 6;
}

int deviation(int valence, int target) {
  return (valence - target) * (valence - target);
}

TriMesh::Point triangle_normal(const TriMesh::Point& a, const TriMesh::Point& b,
                               const TriMesh::Point& c) {
  return OpenMesh::cross(b - a, c - a);
}

}  // namespace

std::size_t equalize_valences(TriMesh& mesh) {
  std::size_t flips = 0;
  for (std::size_t i = 0; i < mesh.n_edges(); ++i) {
    const TriMesh::EdgeHandle eh(static_cast<int>(i));
    if (mesh.status(eh).deleted() || mesh.is_boundary(eh)) continue;
    const auto h0 = mesh.halfedge_handle(eh, 0);
    const auto h1 = mesh.halfedge_handle(eh, 1);
    // Faces (a, b, c) and (b, a, d); after the flip (d, b, c) and (c, a, d).
    const auto a = mesh.from_vertex_handle(h0);
    const auto b = mesh.to_vertex_handle(h0);
    const auto c = mesh.to_vertex_handle(mesh.next_halfedge_handle(h0));
    const auto d = mesh.to_vertex_handle(mesh.next_halfedge_handle(h1));
    const int va = static_cast<int>(mesh.valence(a));
    const int vb = static_cast<int>(mesh.valence(b));
    const int vc = static_cast<int>(mesh.valence(c));
    const int vd = static_cast<int>(mesh.valence(d));
    const int ta = target_valence(mesh, a), tb = target_valence(mesh, b);
    const int tc = target_valence(mesh, c), td = target_valence(mesh, d);
    const int before =
        deviation(va, ta) + deviation(vb, tb) + deviation(vc, tc) + deviation(vd, td);
    const int after = deviation(va - 1, ta) + deviation(vb - 1, tb) + deviation(vc + 1, tc) +
                      deviation(vd + 1, td);
    if (after >= before || !mesh.is_flip_ok(eh)) continue;
    const auto &pa = mesh.point(a), &pb = mesh.point(b);
    const auto &pc = mesh.point(c), &pd = mesh.point(d);
    const TriMesh::Point old_normal = triangle_normal(pa, pb, pc) + triangle_normal(pb, pa, pd);
    if (!(OpenMesh::dot(old_normal, triangle_normal(pd, pb, pc)) > 0.0) ||
        !(OpenMesh::dot(old_normal, triangle_normal(pc, pa, pd)) > 0.0)) {
      continue;  // the quad is not convex enough: a flip would fold it
    }
    mesh.flip(eh);
    ++flips;
  }
  return flips;
}

}  // namespace texgen::surfaces::remesh_detail
