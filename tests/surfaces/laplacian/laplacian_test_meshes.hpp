#pragma once
// Meshes the Laplacian tests make for themselves: icospheres (optionally with tangentially
// jittered vertices, for obtuse non-Delaunay triangles), flat grids with jitter, sheared
// grids with good or bad diagonals, and small helpers to measure the operators.

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>

#include "texgen/surfaces/laplacian/laplacian.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces::testing {

inline TriMesh mesh_from(const std::vector<OpenMesh::Vec3d>& points,
                         const std::vector<std::array<int, 3>>& faces) {
  TriMesh mesh;
  std::vector<TriMesh::VertexHandle> vh;
  for (const auto& p : points) vh.push_back(mesh.add_vertex(p));
  for (const auto& f : faces) mesh.add_face(vh[f[0]], vh[f[1]], vh[f[2]]);
  return mesh;
}

/// Unit icosphere: the icosahedron subdivided `levels` times (V = 10 · 4^levels + 2). With
/// `jitter` > 0 every vertex moves tangentially by up to `jitter` × the local edge length
/// (fixed seed) and goes back onto the sphere: many obtuse triangles.
inline TriMesh make_icosphere(int levels, double jitter = 0.0, std::uint32_t seed = 1) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<OpenMesh::Vec3d> p = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                                    {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                                    {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& q : p) q.normalize();
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      p.push_back((p[a] + p[b]).normalized());
      midpoints.emplace(key, static_cast<int>(p.size()) - 1);
      return static_cast<int>(p.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& t : f) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      next.push_back({t[0], ab, ca});
      next.push_back({t[1], bc, ab});
      next.push_back({t[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    f = std::move(next);
  }
  if (jitter > 0.0) {
    const double edge = 1.1 / std::pow(2.0, levels);  // about the icosphere's edge length
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (auto& q : p) {
      OpenMesh::Vec3d d(u(rng), u(rng), u(rng));
      d -= (d | q) * q;  // tangential
      q = (q + jitter * edge * d).normalized();
    }
  }
  return mesh_from(p, f);
}

/// The unit square as an n × n grid of cells, 2 triangles each, interior vertices moved by
/// up to `jitter` × the spacing in x and y (fixed seed).
inline TriMesh make_grid(int n, double jitter = 0.0, std::uint32_t seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double h = 1.0 / n;
  std::vector<OpenMesh::Vec3d> p;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const bool interior = i > 0 && i < n && j > 0 && j < n;
      const double dx = interior ? jitter * h * u(rng) : 0.0;
      const double dy = interior ? jitter * h * u(rng) : 0.0;
      p.emplace_back(i * h + dx, j * h + dy, 0.0);
    }
  }
  std::vector<std::array<int, 3>> f;
  const auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      f.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      f.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return mesh_from(p, f);
}

/// An n × n grid of parallelograms (x = (i + 0.8 j) h, y = 0.5 j h): with `bad_diagonals`
/// every cell is split along its long diagonal (two obtuse triangles, a negative weight on
/// the diagonal); otherwise along its short one (the Delaunay triangulation).
inline TriMesh make_sheared_grid(int n, bool bad_diagonals) {
  const double h = 1.0 / n;
  std::vector<OpenMesh::Vec3d> p;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) p.emplace_back((i + 0.8 * j) * h, 0.5 * j * h, 0.0);
  }
  std::vector<std::array<int, 3>> f;
  const auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (bad_diagonals) {  // a-c is the long diagonal
        f.push_back({a, b, c});
        f.push_back({a, c, d});
      } else {
        f.push_back({a, b, d});
        f.push_back({b, c, d});
      }
    }
  }
  return mesh_from(p, f);
}

/// One coordinate function (0 = x, 1 = y, 2 = z) of the vertices, or a function of them.
template <typename F>
Eigen::VectorXd vertex_function(const TriMesh& mesh, F&& f) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(mesh.n_vertices()));
  for (const auto vh : mesh.vertices()) {
    const auto& q = mesh.point(vh);
    v[vh.idx()] = f(q[0], q[1], q[2]);
  }
  return v;
}

/// ‖M⁻¹L f - λ f‖_M / ‖λ f‖_M: how far f is from an eigenfunction with eigenvalue λ, in the
/// mass-weighted L2 norm.
inline double eigen_residual(const CotanLaplacian& lap, const Eigen::VectorXd& f, double lambda) {
  const Eigen::VectorXd r = apply_laplacian(lap, f) - lambda * f;
  return std::sqrt(r.dot(lap.mass.cwiseProduct(r))) /
         std::sqrt((lambda * f).dot(lap.mass.cwiseProduct(lambda * f)));
}

/// ‖u - f‖_M / ‖f‖_M for u solving the screened Poisson problem (M - L) u = (1 - λ) M f: the
/// weak (FEM) counterpart of eigen_residual(), which converges on irregular meshes too.
inline double screened_poisson_error(const CotanLaplacian& lap, const Eigen::VectorXd& f,
                                     double lambda) {
  Eigen::SparseMatrix<double> a = -lap.stiffness;
  for (Eigen::Index i = 0; i < f.size(); ++i) a.coeffRef(i, i) += lap.mass[i];
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(a);
  const Eigen::VectorXd r = solver.solve((1.0 - lambda) * lap.mass.cwiseProduct(f)) - f;
  return std::sqrt(r.dot(lap.mass.cwiseProduct(r)) / f.dot(lap.mass.cwiseProduct(f)));
}

/// Faces of a mesh around the origin whose normal points inwards (folded by jitter).
inline int folded_faces(TriMesh& mesh) {
  int folded = 0;
  for (const auto fh : mesh.faces()) {
    if ((mesh.calc_face_normal(fh) | mesh.calc_face_centroid(fh)) <= 0.0) ++folded;
  }
  return folded;
}

/// Total area of the mesh's faces (cross products), object units².
inline double surface_area(const TriMesh& mesh) {
  double area = 0.0;
  for (const auto fh : mesh.faces()) area += mesh.calc_face_area(fh);
  return area;
}

}  // namespace texgen::surfaces::testing
