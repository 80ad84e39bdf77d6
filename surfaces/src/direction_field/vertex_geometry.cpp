#include "direction_field/vertex_geometry.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <glm/geometric.hpp>

#include "texgen/surfaces/direction_field/tangent_transport.hpp"

namespace texgen::surfaces::detail {
namespace {

glm::dvec3 point(const TriMesh& mesh, TriMesh::VertexHandle v) {
  const TriMesh::Point& p = mesh.point(v);
  return {p[0], p[1], p[2]};
}

}  // namespace

FieldVertices field_vertices(const TriMesh& mesh) {
  const std::size_t n = mesh.n_vertices();
  FieldVertices out;
  out.normal.assign(n, glm::dvec3(0.0));
  out.e1.assign(n, glm::dvec3(0.0));
  out.e2.assign(n, glm::dvec3(0.0));
  out.area.assign(n, 0.0);
  out.active.assign(n, false);
  for (const TriMesh::FaceHandle f : mesh.faces()) {
    if (mesh.status(f).deleted()) continue;
    glm::dvec3 p[3];
    TriMesh::VertexHandle v[3];
    int k = 0;
    for (const TriMesh::VertexHandle vh : mesh.fv_range(f)) {
      v[k] = vh;
      p[k++] = point(mesh, vh);
    }
    const double area = 0.5 * glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
    for (const TriMesh::VertexHandle vh : v) {
      out.area[static_cast<std::size_t>(vh.idx())] += area / 3.0;
      out.active[static_cast<std::size_t>(vh.idx())] = true;
    }
  }
  for (const TriMesh::VertexHandle vh : mesh.vertices()) {
    const auto i = static_cast<std::size_t>(vh.idx());
    if (!out.active[i] || mesh.status(vh).deleted()) {
      out.active[i] = false;
      continue;
    }
    const TriMesh::Normal& m = mesh.normal(vh);
    glm::dvec3 nrm{m[0], m[1], m[2]};
    const double len = glm::length(nrm);
    nrm = len > 0.0 && std::isfinite(len) ? nrm / len : glm::dvec3(0.0, 0.0, 1.0);
    out.normal[i] = nrm;
    out.e1[i] = any_perpendicular(nrm);
    out.e2[i] = glm::cross(nrm, out.e1[i]);
  }
  return out;
}

std::vector<FieldEdge> field_edges(const TriMesh& mesh, const FieldVertices& vertices) {
  std::vector<FieldEdge> edges;
  edges.reserve(mesh.n_edges());
  for (const TriMesh::EdgeHandle e : mesh.edges()) {
    if (mesh.status(e).deleted()) continue;
    const TriMesh::HalfedgeHandle h = mesh.halfedge_handle(e, 0);
    const TriMesh::VertexHandle a = mesh.from_vertex_handle(h), b = mesh.to_vertex_handle(h);
    const auto ia = static_cast<std::size_t>(a.idx()), ib = static_cast<std::size_t>(b.idx());
    if (!vertices.active[ia] || !vertices.active[ib]) continue;
    double cot = 0.0;
    int faces = 0;
    for (const TriMesh::HalfedgeHandle side : {h, mesh.opposite_halfedge_handle(h)}) {
      const TriMesh::FaceHandle f = mesh.face_handle(side);
      if (!f.is_valid() || mesh.status(f).deleted()) continue;
      const glm::dvec3 o = point(mesh, mesh.to_vertex_handle(mesh.next_halfedge_handle(side)));
      const glm::dvec3 u = point(mesh, a) - o, w = point(mesh, b) - o;
      const double cross = glm::length(glm::cross(u, w));
      if (cross > 0.0) cot += glm::dot(u, w) / cross;
      ++faces;
    }
    if (faces == 0) continue;
    FieldEdge edge;
    edge.i = a.idx();
    edge.j = b.idx();
    // Obtuse and non-Delaunay edges give negative weights, which would make the energy
    // indefinite; a small positive floor keeps them as weak links.
    edge.weight = std::max(0.5 * cot, 0.02);
    const glm::dvec3 carried =
        transport_tangent(vertices.e1[ib], vertices.normal[ib], vertices.normal[ia]);
    edge.angle = std::atan2(glm::dot(carried, vertices.e2[ia]), glm::dot(carried, vertices.e1[ia]));
    edges.push_back(edge);
  }
  return edges;
}

VertexCurvature vertex_curvature(const TriMesh& mesh, const FieldVertices& vertices) {
  VertexCurvature out{std::vector<std::complex<double>>(mesh.n_vertices(), 0.0),
                      std::vector<double>(mesh.n_vertices(), 0.0)};
  std::vector<double> weight(mesh.n_vertices(), 0.0);
  for (const TriMesh::FaceHandle f : mesh.faces()) {
    if (mesh.status(f).deleted()) continue;
    glm::dvec3 p[3], n[3];
    std::size_t id[3];
    int k = 0;
    for (const TriMesh::VertexHandle vh : mesh.fv_range(f)) {
      id[k] = static_cast<std::size_t>(vh.idx());
      p[k] = point(mesh, vh);
      n[k] = vertices.normal[id[k]];
      ++k;
    }
    const glm::dvec3 cross = glm::cross(p[1] - p[0], p[2] - p[0]);
    const double twice_area = glm::length(cross);
    if (!(twice_area > 0.0)) continue;
    const glm::dvec3 fn = cross / twice_area;
    const glm::dvec3 u = glm::normalize(p[1] - p[0]), v = glm::cross(fn, u);
    // Least squares for II = [a b; b c]: II (e.u, e.v) = (dn.u, dn.v) over the three edges.
    Eigen::Matrix<double, 6, 3> m = Eigen::Matrix<double, 6, 3>::Zero();
    Eigen::Matrix<double, 6, 1> rhs;
    for (int e = 0; e < 3; ++e) {
      const int from = (e + 1) % 3, to = (e + 2) % 3;
      const glm::dvec3 edge = p[to] - p[from], dn = n[to] - n[from];
      const double eu = glm::dot(edge, u), ev = glm::dot(edge, v);
      m(2 * e, 0) = eu;
      m(2 * e, 1) = ev;
      m(2 * e + 1, 1) = eu;
      m(2 * e + 1, 2) = ev;
      rhs(2 * e) = glm::dot(dn, u);
      rhs(2 * e + 1) = glm::dot(dn, v);
    }
    const Eigen::Vector3d abc = (m.transpose() * m).ldlt().solve(m.transpose() * rhs);
    if (!abc.allFinite()) continue;
    const auto shape = [&](const glm::dvec3& x, const glm::dvec3& y) {
      const double xu = glm::dot(x, u), xv = glm::dot(x, v), yu = glm::dot(y, u),
                   yv = glm::dot(y, v);
      return abc(0) * xu * yu + abc(1) * (xu * yv + xv * yu) + abc(2) * xv * yv;
    };
    const double share = 0.5 * twice_area / 3.0;
    for (const std::size_t i : id) {
      const double a = shape(vertices.e1[i], vertices.e1[i]);
      const double b = shape(vertices.e1[i], vertices.e2[i]);
      const double c = shape(vertices.e2[i], vertices.e2[i]);
      out.anisotropy[i] += share * std::complex<double>(a - c, 2.0 * b);
      out.mean[i] += share * 0.5 * (a + c);
      weight[i] += share;
    }
  }
  for (std::size_t i = 0; i < weight.size(); ++i)
    if (weight[i] > 0.0) {
      out.anisotropy[i] /= weight[i];
      out.mean[i] /= weight[i];
    }
  return out;
}

}  // namespace texgen::surfaces::detail
