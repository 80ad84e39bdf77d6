#include "laplacian/intrinsic_triangulation.hpp"

#include <array>
#include <cmath>
#include <deque>

#include "laplacian/triangle_geometry.hpp"

namespace texgen::surfaces::laplacian_detail {

namespace {

double halfedge_length(const IntrinsicTriangulation& t, int h) {
  return t.length[h / 2];
}

/// The face of `h` as (h, next, next of next) and its lengths (corner i opposite hs[i]).
struct FaceLengths {
  std::array<int, 3> hs;
  std::array<double, 3> l;
};
FaceLengths face_lengths(const IntrinsicTriangulation& t, int h) {
  FaceLengths f;
  f.hs = {h, t.next[h], t.next[t.next[h]]};
  for (int i = 0; i < 3; ++i) f.l[i] = halfedge_length(t, f.hs[i]);
  return f;
}

/// Weight scale of a face with lengths l and area: half the sum of its corner cotangents.
double face_scale(const std::array<double, 3>& l, double area) {
  return (l[0] * l[0] + l[1] * l[1] + l[2] * l[2]) / (8.0 * area);
}

/// Makes (h0, h1, h2) the halfedge cycle of face f.
void set_face(IntrinsicTriangulation& t, int f, int h0, int h1, int h2) {
  t.next[h0] = h1;
  t.next[h1] = h2;
  t.next[h2] = h0;
  t.face[h0] = t.face[h1] = t.face[h2] = f;
  t.face_halfedge[f] = h0;
}

bool is_interior(const IntrinsicTriangulation& t, int e) {
  const int f0 = t.face[2 * e], f1 = t.face[2 * e + 1];
  return f0 >= 0 && f1 >= 0 && f0 != f1;
}

/// cot of the corner opposite `h` in its face; adds that face's weight scale to `scale`.
double opposite_cotangent(const IntrinsicTriangulation& t, int h, double& scale) {
  const FaceLengths f = face_lengths(t, h);
  const double area = triangle_area(f.l);
  scale += face_scale(f.l, area);
  return corner_cotangents(f.l, area)[0];
}

bool is_non_delaunay(const IntrinsicTriangulation& t, int e) {
  double scale = 0.0;
  const double weight =
      0.5 * (opposite_cotangent(t, 2 * e, scale) + opposite_cotangent(t, 2 * e + 1, scale));
  return weight_is_negative(weight, scale);
}

/// Flips interior edge e (a-b between faces (a,b,c) and (b,a,d)) to c-d. The new length
/// comes from unfolding both triangles into the plane along a-b. Returns false (and changes
/// nothing) when a new triangle would be degenerate.
bool flip_edge(IntrinsicTriangulation& t, int e) {
  const int h0 = 2 * e, h1 = 2 * e + 1;
  const int h0n = t.next[h0], h0p = t.next[h0n];
  const int h1n = t.next[h1], h1p = t.next[h1n];
  const double l_ab = t.length[e];
  const double l_bc = halfedge_length(t, h0n), l_ca = halfedge_length(t, h0p);
  const double l_ad = halfedge_length(t, h1n), l_db = halfedge_length(t, h1p);
  const double area0 = triangle_area({l_ab, l_bc, l_ca});
  const double area1 = triangle_area({l_ab, l_ad, l_db});
  // a = (0, 0), b = (l_ab, 0), c above the x axis, d below it.
  const double xc = (l_ab * l_ab + l_ca * l_ca - l_bc * l_bc) / (2.0 * l_ab);
  const double yc = 2.0 * area0 / l_ab;
  const double xd = (l_ab * l_ab + l_ad * l_ad - l_db * l_db) / (2.0 * l_ab);
  const double yd = -2.0 * area1 / l_ab;
  const double l_cd = std::hypot(xc - xd, yc - yd);
  const std::array<double, 3> new0{l_cd, l_ca, l_ad}, new1{l_cd, l_db, l_bc};
  if (is_degenerate(triangle_area(new0), new0) || is_degenerate(triangle_area(new1), new1)) {
    return false;
  }
  const int f0 = t.face[h0], f1 = t.face[h1];
  const int c = t.tail[h0p], d = t.tail[h1p];
  // New faces (d, c, a) = h0, h0p, h1n and (c, d, b) = h1, h1p, h0n.
  set_face(t, f0, h0, h0p, h1n);
  set_face(t, f1, h1, h1p, h0n);
  t.tail[h0] = d;
  t.tail[h1] = c;
  t.length[e] = l_cd;
  return true;
}

}  // namespace

IntrinsicTriangulation make_intrinsic_triangulation(const TriMesh& mesh) {
  IntrinsicTriangulation t;
  t.vertex_count = mesh.n_vertices();
  t.next.assign(mesh.n_halfedges(), -1);
  t.tail.assign(mesh.n_halfedges(), -1);
  t.face.assign(mesh.n_halfedges(), -1);
  t.face_halfedge.assign(mesh.n_faces(), -1);
  t.length.assign(mesh.n_edges(), 0.0);
  for (const auto eh : mesh.all_edges()) {
    const auto h = mesh.halfedge_handle(eh, 0);
    t.length[eh.idx()] =
        (mesh.point(mesh.to_vertex_handle(h)) - mesh.point(mesh.from_vertex_handle(h))).norm();
  }
  for (const auto h : mesh.all_halfedges()) t.tail[h.idx()] = mesh.from_vertex_handle(h).idx();
  for (const auto fh : mesh.all_faces()) {
    if (!is_live_face(mesh, fh)) continue;
    const int h = mesh.halfedge_handle(fh).idx();
    const int hn = mesh.next_halfedge_handle(mesh.halfedge_handle(fh)).idx();
    const int hp = mesh.prev_halfedge_handle(mesh.halfedge_handle(fh)).idx();
    const std::array<double, 3> l{t.length[h / 2], t.length[hn / 2], t.length[hp / 2]};
    if (is_degenerate(triangle_area(l), l)) {
      ++t.degenerate_faces;
      continue;
    }
    set_face(t, fh.idx(), h, hn, hp);
    ++t.used_faces;
  }
  return t;
}

std::size_t flip_to_delaunay(IntrinsicTriangulation& t, std::size_t max_flips, bool& cap_reached) {
  const int edges = static_cast<int>(t.length.size());
  std::deque<int> queue;
  std::vector<char> queued(t.length.size(), 0);
  for (int e = 0; e < edges; ++e) {
    if (is_interior(t, e)) {
      queue.push_back(e);
      queued[e] = 1;
    }
  }
  std::size_t flips = 0;
  cap_reached = false;
  while (!queue.empty()) {
    const int e = queue.front();
    queue.pop_front();
    queued[e] = 0;
    if (!is_interior(t, e) || !is_non_delaunay(t, e)) continue;
    if (flips >= max_flips) {
      cap_reached = true;
      break;
    }
    if (!flip_edge(t, e)) continue;
    ++flips;
    const int h0 = 2 * e, h1 = 2 * e + 1;
    for (const int h : {t.next[h0], t.next[t.next[h0]], t.next[h1], t.next[t.next[h1]]}) {
      if (!queued[h / 2]) {
        queue.push_back(h / 2);
        queued[h / 2] = 1;
      }
    }
  }
  return flips;
}

EdgeWeights cotan_weights(const IntrinsicTriangulation& t) {
  EdgeWeights weights(t.length.size());
  for (const int h : t.face_halfedge) {
    if (h < 0) continue;
    const FaceLengths f = face_lengths(t, h);
    const double area = triangle_area(f.l);
    const std::array<double, 3> cot = corner_cotangents(f.l, area);
    const double scale = face_scale(f.l, area);
    for (int i = 0; i < 3; ++i) {
      const int hi = f.hs[i];
      weights.add(static_cast<std::size_t>(hi / 2), t.tail[hi], t.tail[t.next[hi]], 0.5 * cot[i],
                  scale);
    }
  }
  return weights;
}

Eigen::VectorXd vertex_masses(const IntrinsicTriangulation& t) {
  Eigen::VectorXd mass = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(t.vertex_count));
  for (const int h : t.face_halfedge) {
    if (h < 0) continue;
    const FaceLengths f = face_lengths(t, h);
    const double area = triangle_area(f.l);
    const std::array<double, 3> m = mixed_voronoi_areas(f.l, corner_cotangents(f.l, area), area);
    // Corner i (opposite hs[i]) is the tail of hs[i + 2].
    for (int i = 0; i < 3; ++i) mass[t.tail[f.hs[(i + 2) % 3]]] += m[i];
  }
  return mass;
}

}  // namespace texgen::surfaces::laplacian_detail
