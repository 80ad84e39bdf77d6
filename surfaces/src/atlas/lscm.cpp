#include "atlas/lscm.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/Sparse>
#include <glm/geometric.hpp>

namespace texgen::surfaces::detail {

namespace {

// The triangle's corners in an orthonormal frame of its plane: q0 at the origin, q1 on +x,
// q2 above the x axis (counter-clockwise, as the 3D corner order).
std::array<glm::dvec2, 3> planar_corners(const glm::dvec3& p0, const glm::dvec3& p1,
                                         const glm::dvec3& p2) {
  const glm::dvec3 e1 = p1 - p0;
  const glm::dvec3 e2 = p2 - p0;
  const double length1 = glm::length(e1);
  const glm::dvec3 x = e1 / length1;
  const glm::dvec3 normal = glm::normalize(glm::cross(e1, e2));
  const glm::dvec3 y = glm::cross(normal, x);
  return {glm::dvec2(0.0), glm::dvec2(length1, 0.0), glm::dvec2(glm::dot(e2, x), glm::dot(e2, y))};
}

// Side of a degenerate face's made-up triangle relative to the face's longest edge.
constexpr double kMadeUpScale = 1e-3;

std::size_t farthest_vertex(const AtlasFaces& table, const ChartLayout& layout,
                            const glm::dvec3& from) {
  std::size_t best = 0;
  double best_distance = -1.0;
  for (std::size_t i = 0; i < layout.vertices.size(); ++i) {
    const glm::dvec3 d = table.positions[layout.vertices[i]] - from;
    const double distance = glm::dot(d, d);
    if (distance > best_distance) {
      best_distance = distance;
      best = i;
    }
  }
  return best;
}

}  // namespace

bool flatten_lscm(const AtlasFaces& table, ChartLayout& layout) {
  const std::size_t n = layout.vertices.size();
  const std::size_t pin_a = farthest_vertex(table, layout, table.positions[layout.vertices[0]]);
  const std::size_t pin_b = farthest_vertex(table, layout, table.positions[layout.vertices[pin_a]]);
  if (pin_a == pin_b) return false;
  const double pin_distance = glm::length(table.positions[layout.vertices[pin_b]] -
                                          table.positions[layout.vertices[pin_a]]);

  // Unknowns: z = u + i v of every free vertex. LSCM in complex form (Levy et al. 2002): per
  // triangle the conformality residual sum_k w_k z_k, w_k = i (q_{k+2} - q_{k+1}) / sqrt(2
  // area); its real and imaginary parts are the two Cauchy-Riemann residuals. The normal
  // equations W^H W z = -W^H W_pinned z_pinned are Hermitian with half the unknowns (and a
  // quarter of the entries) of the real (u, v) system.
  using Complex = std::complex<double>;
  std::vector<std::int32_t> free_index(n, -1);
  std::int32_t free_count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i != pin_a && i != pin_b) free_index[i] = free_count++;
  }
  std::vector<Complex> pinned(n, Complex(0.0));
  pinned[pin_b] = Complex(pin_distance, 0.0);

  const auto unknowns = static_cast<Eigen::Index>(free_count);
  std::vector<Eigen::Triplet<Complex>> triplets;
  triplets.reserve(layout.faces.size() * 6);
  Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(unknowns);

  for (std::size_t t = 0; t < layout.faces.size(); ++t) {
    const auto& corner = layout.corners[t];
    const std::uint32_t f = layout.faces[t];
    const auto q = planar_corners(corner_position(table, f, 0), corner_position(table, f, 1),
                                  corner_position(table, f, 2));
    const double twice_area = q[1].x * q[2].y;
    if (!(twice_area > 0.0)) continue;
    const double weight = 1.0 / std::sqrt(twice_area);
    std::array<Complex, 3> w{};
    Complex pinned_sum(0.0);
    for (std::size_t k = 0; k < 3; ++k) {
      const glm::dvec2 e = q[(k + 2) % 3] - q[(k + 1) % 3];
      w[k] = Complex(-e.y * weight, e.x * weight);
      if (free_index[corner[k]] < 0) pinned_sum += w[k] * pinned[corner[k]];
    }
    for (std::size_t a = 0; a < 3; ++a) {
      const std::int32_t ia = free_index[corner[a]];
      if (ia < 0) continue;
      rhs[ia] -= std::conj(w[a]) * pinned_sum;
      for (std::size_t b = 0; b < 3; ++b) {
        const std::int32_t ib = free_index[corner[b]];
        if (ib < 0 || ib > ia) continue;  // lower triangle only
        triplets.emplace_back(ia, ib, std::conj(w[a]) * w[b]);
      }
    }
  }
  Eigen::SparseMatrix<Complex> normal_matrix(unknowns, unknowns);
  normal_matrix.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<Complex>, Eigen::Lower> solver(normal_matrix);
  if (solver.info() != Eigen::Success) return false;
  const Eigen::VectorXcd solution = solver.solve(rhs);
  if (solver.info() != Eigen::Success) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Complex z = free_index[i] < 0 ? pinned[i] : solution[free_index[i]];
    layout.uv[i] = glm::dvec2(z.real(), z.imag());
    if (!std::isfinite(layout.uv[i].x) || !std::isfinite(layout.uv[i].y)) return false;
  }
  return true;
}

void flatten_single_face(const AtlasFaces& table, ChartLayout& layout) {
  const std::uint32_t f = layout.faces.front();
  const AtlasFace& face = table.faces[f];
  const auto& corner = layout.corners.front();
  if (!face.degenerate) {
    const auto q = planar_corners(corner_position(table, f, 0), corner_position(table, f, 1),
                                  corner_position(table, f, 2));
    for (std::size_t k = 0; k < 3; ++k) layout.uv[corner[k]] = q[k];
    return;
  }
  // Small, so that its uv area (which has no 3D area to match) barely changes the figures;
  // packing still gives it at least a texel.
  double side = std::max({face.edge_length[0], face.edge_length[1], face.edge_length[2]});
  if (!(side > 0.0) || !std::isfinite(side)) side = table.mean_edge_length;
  if (!(side > 0.0) || !std::isfinite(side)) side = 1.0;
  side *= kMadeUpScale;
  layout.uv[corner[0]] = glm::dvec2(0.0);
  layout.uv[corner[1]] = glm::dvec2(side, 0.0);
  layout.uv[corner[2]] = glm::dvec2(0.5 * side, 0.5 * std::sqrt(3.0) * side);
}

}  // namespace texgen::surfaces::detail
