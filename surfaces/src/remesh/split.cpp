// Splitting long edges at their midpoints.

#include "remesh/operations.hpp"

namespace texgen::surfaces::remesh_detail {

std::size_t split_long_edges(TriMesh& mesh, double high) {
  const double high2 = high * high;
  std::size_t splits = 0;
  // Pass by pass over the edges there were at the start of the pass, so every long edge is
  // halved once per pass (splitting the new edges at once grows needles without end). Each
  // pass halves the longest edges: 64 passes cover any finite ratio of edge to `high`.
  for (int pass = 0; pass < 64; ++pass) {
    const std::size_t edges = mesh.n_edges();
    std::size_t split_now = 0;
    for (std::size_t i = 0; i < edges; ++i) {
      const TriMesh::EdgeHandle eh(static_cast<int>(i));
      if (mesh.status(eh).deleted()) continue;
      const auto heh = mesh.halfedge_handle(eh, 0);
      const TriMesh::Point& a = mesh.point(mesh.from_vertex_handle(heh));
      const TriMesh::Point& b = mesh.point(mesh.to_vertex_handle(heh));
      if ((b - a).sqrnorm() <= high2) continue;
      mesh.split(eh, (a + b) * 0.5);
      ++split_now;
    }
    splits += split_now;
    if (split_now == 0) break;
  }
  return splits;
}

}  // namespace texgen::surfaces::remesh_detail
