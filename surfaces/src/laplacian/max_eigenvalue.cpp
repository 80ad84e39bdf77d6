#include "texgen/surfaces/laplacian/max_eigenvalue.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "texgen/core/error.hpp"

namespace texgen::surfaces {

namespace {

/// A fixed pseudo-random value in [-0.5, 0.5) for index i (splitmix64).
double start_value(std::uint64_t i) {
  std::uint64_t z = i + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53 - 0.5;
}

/// max_i (A_ii + Σ_{j≠i} |A_ij|) for A = S (-L) S: an upper bound of A's eigenvalues.
double gershgorin_bound(const Eigen::SparseMatrix<double>& stiffness, const Eigen::VectorXd& s) {
  Eigen::VectorXd row = Eigen::VectorXd::Zero(s.size());
  for (Eigen::Index col = 0; col < stiffness.outerSize(); ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(stiffness, col); it; ++it) {
      const double a = -it.value() * s[it.row()] * s[it.col()];
      row[it.row()] += it.row() == it.col() ? a : std::abs(a);
    }
  }
  return row.size() > 0 ? std::max(0.0, row.maxCoeff()) : 0.0;
}

}  // namespace

double estimate_max_eigenvalue(const CotanLaplacian& laplacian, int iterations) {
  const Eigen::SparseMatrix<double>& stiffness = laplacian.stiffness;
  const Eigen::Index n = laplacian.mass.size();
  if (iterations < 1) {
    throw core::Error("estimate_max_eigenvalue",
                      "iterations " + std::to_string(iterations) + " must be >= 1");
  }
  if (stiffness.rows() != n || stiffness.cols() != n) {
    throw core::Error("estimate_max_eigenvalue", "stiffness and mass sizes differ");
  }
  // S = M^{-1/2}, 0 for mass-0 vertices (they drop out of A = S (-L) S).
  Eigen::VectorXd s(n);
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double m = laplacian.mass[i];
    s[i] = m > 0.0 ? 1.0 / std::sqrt(m) : 0.0;
    x[i] = m > 0.0 ? start_value(static_cast<std::uint64_t>(i)) : 0.0;
  }
  double norm = x.norm();
  if (!(norm > 0.0)) return 0.0;
  x /= norm;
  double rayleigh = 0.0;
  for (int k = 0; k < iterations; ++k) {
    const Eigen::VectorXd sx = s.cwiseProduct(x);
    const Eigen::VectorXd y = -s.cwiseProduct(stiffness * sx);
    rayleigh = x.dot(y);
    norm = y.norm();
    if (!(norm > 0.0)) return 0.0;  // L = 0 on the massive vertices
    x = y / norm;
  }
  return std::min(kMaxEigenvalueSafetyFactor * rayleigh, gershgorin_bound(stiffness, s));
}

}  // namespace texgen::surfaces
