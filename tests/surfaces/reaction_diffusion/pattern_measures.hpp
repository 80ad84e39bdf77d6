#pragma once
// Measures of a grown mesh pattern that the tests compare with linear theory: the energy per
// spherical-harmonic degree on a sphere, and the local wavelength from the Rayleigh quotient
// of the pattern over a region (k² = ∫|∇t|² / ∫(t - mean)²) on the intrinsic Delaunay
// triangulation of its vertices.

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include "texgen/surfaces/mesh/surface_mesh.hpp"
#include "texgen/surfaces/reaction_diffusion/simulate.hpp"

namespace texgen::surfaces::rd::testing {

inline glm::dvec3 point_of(const TriMesh& mesh, TriMesh::VertexHandle v) {
  const TriMesh::Point& p = mesh.point(v);
  return {p[0], p[1], p[2]};
}

/// Σ_m c_lm² for l = 0..max_degree of `values` on a mesh centred on the origin (c_lm =
/// ∫ values·Y_lm over the directions, vertex areas as weights, real orthonormal harmonics).
inline std::vector<double> sphere_degree_energy(const TriMesh& mesh,
                                                const std::vector<double>& values, int max_degree) {
  std::vector<double> area(mesh.n_vertices(), 0.0);
  for (const TriMesh::FaceHandle f : mesh.faces()) {
    glm::dvec3 p[3];
    int idx[3], k = 0;
    for (const TriMesh::VertexHandle v : mesh.fv_range(f))
      idx[k] = v.idx(), p[k++] = point_of(mesh, v);
    const double a = glm::length(glm::cross(p[1] - p[0], p[2] - p[0])) / 6.0;
    for (int i : idx) area[static_cast<std::size_t>(i)] += a;
  }
  const int L = max_degree;
  std::vector<double> coefficient_cos((L + 1) * (L + 1), 0.0), coefficient_sin = coefficient_cos;
  std::vector<double> legendre((L + 1) * (L + 1));
  for (const TriMesh::VertexHandle v : mesh.vertices()) {
    const glm::dvec3 d = glm::normalize(point_of(mesh, v));
    const double x = d.z, s = std::sqrt(std::max(0.0, 1.0 - x * x));
    const double phi = std::atan2(d.y, d.x);
    // Associated Legendre P_l^m(x) by the standard recurrences (no Condon-Shortley phase:
    // signs do not change the energies).
    for (int m = 0; m <= L; ++m) {
      double pmm = 1.0;
      for (int i = 1; i <= m; ++i) pmm *= (2 * i - 1) * s;
      legendre[m * (L + 1) + m] = pmm;
      if (m < L) legendre[(m + 1) * (L + 1) + m] = x * (2 * m + 1) * pmm;
      for (int l = m + 2; l <= L; ++l) {
        legendre[l * (L + 1) + m] = ((2 * l - 1) * x * legendre[(l - 1) * (L + 1) + m] -
                                     (l + m - 1) * legendre[(l - 2) * (L + 1) + m]) /
                                    (l - m);
      }
    }
    const double w =
        area[static_cast<std::size_t>(v.idx())] * values[static_cast<std::size_t>(v.idx())];
    for (int l = 0; l <= L; ++l) {
      for (int m = 0; m <= l; ++m) {
        double ratio = 1.0;  // (l - m)! / (l + m)!
        for (int i = l - m + 1; i <= l + m; ++i) ratio /= i;
        const double norm = std::sqrt((2 * l + 1) / (4.0 * std::numbers::pi) * ratio) *
                            (m == 0 ? 1.0 : std::numbers::sqrt2);
        const double y = norm * legendre[l * (L + 1) + m];
        coefficient_cos[l * (L + 1) + m] += w * y * std::cos(m * phi);
        coefficient_sin[l * (L + 1) + m] += w * y * std::sin(m * phi);
      }
    }
  }
  std::vector<double> energy(L + 1, 0.0);
  for (int l = 0; l <= L; ++l) {
    for (int m = 0; m <= l; ++m) {
      const double c = coefficient_cos[l * (L + 1) + m], sn = coefficient_sin[l * (L + 1) + m];
      energy[l] += c * c + (m == 0 ? 0.0 : sn * sn);
    }
  }
  return energy;
}

/// 2π / k with k² = Σ_edges w_ij (t_i - t_j)² / Σ_i M_i (t_i - mean)² over the cells whose
/// position satisfies `inside` (edges with both ends inside), w and M the intrinsic-Delaunay
/// cotan operator's (`op`, pattern units): the Dirichlet energy of the smoothest piecewise-
/// linear interpolant of the cells (Rippa), so a badly shaped triangulation of the same
/// vertices (obtuse, jittered) does not read as a finer pattern. The pattern's harmonics make
/// it read below the fundamental λ: it compares regions and meshes with each other.
inline double dirichlet_wavelength(const DiffusionOperator& op,
                                   const std::vector<Eigen::Vector3d>& positions,
                                   const std::vector<float>& t,
                                   const std::function<bool(const Eigen::Vector3d&)>& inside) {
  double mass = 0.0, sum = 0.0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (!inside(positions[i])) continue;
    mass += op.mass[static_cast<Eigen::Index>(i)];
    sum += op.mass[static_cast<Eigen::Index>(i)] * static_cast<double>(t[i]);
  }
  const double mean = sum / mass;
  double variance = 0.0, energy = 0.0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (!inside(positions[i])) continue;
    const double d = static_cast<double>(t[i]) - mean;
    variance += op.mass[static_cast<Eigen::Index>(i)] * d * d;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(
             op.stiffness, static_cast<Eigen::Index>(i));
         it; ++it) {
      const auto j = static_cast<std::size_t>(it.col());
      if (j <= i || !inside(positions[j])) continue;
      const double e = static_cast<double>(t[i]) - static_cast<double>(t[j]);
      energy += it.value() * e * e;
    }
  }
  return 2.0 * std::numbers::pi / std::sqrt(energy / variance);
}

}  // namespace texgen::surfaces::rd::testing
