#pragma once
/// \file
/// A discrete Laplace–Beltrami operator on a triangle mesh, as the pair (stiffness L, lumped
/// mass M) with Δu ≈ M⁻¹ L u, what building it found, and the two operations every caller
/// needs (M⁻¹ with mass-0 vertices left out, and M⁻¹ L u). Built by build_cotan_laplacian()
/// (cotan_laplacian.hpp) and build_anisotropic_laplacian() (anisotropic_laplacian.hpp).
///
/// Mass 0: a vertex that no usable face touches (isolated, deleted, or only on skipped
/// degenerate faces) has mass 0 and an all-zero row and column in L. Never divide by
/// `mass` directly: use inverse_mass() or apply_laplacian(), which give 0 there, so such a
/// vertex simply does not diffuse (explicit steps leave its value unchanged).

#include <cstddef>
#include <string>

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <nlohmann/json_fwd.hpp>

namespace texgen::surfaces {

/// What building a Laplacian found and did. Edge counts are over the triangulation the
/// operator was built on (after flips for the intrinsic Delaunay cotan operator); an edge is
/// interior when two usable faces share it and boundary when only one does.
struct LaplacianReport {
  /// "cotan", "cotan_intrinsic_delaunay" or "anisotropic".
  std::string method;
  std::size_t vertices = 0;           ///< n = mesh.n_vertices(), the size of L and mass
  std::size_t isolated_vertices = 0;  ///< vertices with mass 0 (no usable face)
  std::size_t faces = 0;              ///< faces that contributed (live, not degenerate)
  /// Live faces left out because their area is not finite or at most 1e-12 · (longest
  /// edge)² (zero-area and needle-thin slivers): they add nothing to L or the mass.
  std::size_t degenerate_faces = 0;
  std::size_t edges = 0;           ///< edges with at least one usable face
  std::size_t boundary_edges = 0;  ///< edges with exactly one usable face
  /// Interior edges with a negative weight (cot α + cot β < 0, with a tolerance of
  /// 1e-12 · (|cot α| + |cot β| + 1)) in the input triangulation.
  std::size_t negative_weights_before = 0;
  std::size_t flips = 0;  ///< intrinsic edge flips performed (0 when not asked for)
  /// Interior edges still negative in the triangulation L was built from: 0 after a
  /// completed intrinsic Delaunay flip pass; for the anisotropic operator the same count as
  /// negative_weights_before (its negative weights cannot be flipped away in general).
  std::size_t negative_weights_after = 0;
  /// Boundary edges whose single cotangent (weight) is negative (obtuse angle opposite a
  /// boundary edge); they cannot be flipped.
  std::size_t negative_boundary_weights = 0;
  /// Smallest off-diagonal weight w_ij over all edges (interior and boundary) of the final
  /// triangulation; 0 when there are no edges.
  double min_weight_after = 0.0;
  /// Flipping stopped at its cap (50 × edges flips) with non-Delaunay edges left.
  bool flip_cap_reached = false;
};

/// The manifest form of a report: an object with the fields above under their names.
void to_json(nlohmann::json& j, const LaplacianReport& report);

/// A discrete Laplacian: Δu ≈ M⁻¹ L u at every vertex with mass > 0. Vectors are indexed
/// by OpenMesh vertex index (vertex handles never change, so they stay valid on the mesh).
struct CotanLaplacian {
  /// L, n × n, symmetric, negative semi-definite, every row sums to 0 (up to rounding):
  /// L_ij = w_ij for the edges ij, L_ii = -Σ_j w_ij. Units: dimensionless for the cotan
  /// operator (diffusivity units for the anisotropic one).
  Eigen::SparseMatrix<double> stiffness;
  /// Lumped mixed-Voronoi area per vertex (object units²), >= 0, sum = area of the
  /// usable faces. 0 for vertices without usable faces (see the file comment).
  Eigen::VectorXd mass;
  LaplacianReport report;
};

/// 1 / mass per vertex, and 0 where the mass is 0 (those vertices are left out of
/// diffusion). Length n.
Eigen::VectorXd inverse_mass(const CotanLaplacian& laplacian);

/// M⁻¹ L u (≈ Δu), 0 at mass-0 vertices. `u` must have length n; throws core::Error
/// otherwise.
Eigen::VectorXd apply_laplacian(const CotanLaplacian& laplacian, const Eigen::VectorXd& u);

}  // namespace texgen::surfaces
