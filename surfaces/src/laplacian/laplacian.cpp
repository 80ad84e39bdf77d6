#include "texgen/surfaces/laplacian/laplacian.hpp"

#include <string>

#include "texgen/core/error.hpp"

namespace texgen::surfaces {

Eigen::VectorXd inverse_mass(const CotanLaplacian& laplacian) {
  Eigen::VectorXd inv(laplacian.mass.size());
  for (Eigen::Index i = 0; i < inv.size(); ++i) {
    inv[i] = laplacian.mass[i] > 0.0 ? 1.0 / laplacian.mass[i] : 0.0;
  }
  return inv;
}

Eigen::VectorXd apply_laplacian(const CotanLaplacian& laplacian, const Eigen::VectorXd& u) {
  if (u.size() != laplacian.stiffness.cols()) {
    throw core::Error("apply_laplacian", "the vector has " + std::to_string(u.size()) +
                                             " entries, the operator " +
                                             std::to_string(laplacian.stiffness.cols()));
  }
  const Eigen::VectorXd lu = laplacian.stiffness * u;
  return inverse_mass(laplacian).cwiseProduct(lu);
}

}  // namespace texgen::surfaces
