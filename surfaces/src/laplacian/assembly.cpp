#include "laplacian/assembly.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include <Eigen/SparseCore>

#include "laplacian/triangle_geometry.hpp"
#include "texgen/core/error.hpp"

namespace texgen::surfaces::laplacian_detail {

bool is_live_face(const TriMesh& mesh, TriMesh::FaceHandle face) {
  if (mesh.status(face).deleted()) return false;
  for (const auto vh : mesh.fv_range(face)) {
    if (mesh.status(vh).deleted()) {
      throw core::Error("laplacian", "face " + std::to_string(face.idx()) +
                                         " is live but uses deleted vertex " +
                                         std::to_string(vh.idx()) +
                                         "; delete the face too or garbage-collect the mesh");
    }
  }
  return true;
}

EdgeCounts count_edges(const EdgeWeights& weights) {
  EdgeCounts counts;
  bool first = true;
  for (const auto& e : weights.edges()) {
    if (e.faces == 0) continue;
    ++counts.edges;
    const bool negative = weight_is_negative(e.weight, e.scale);
    if (e.faces == 1) {
      ++counts.boundary_edges;
      if (negative) ++counts.negative_boundary;
    } else if (negative) {
      ++counts.negative_interior;
    }
    counts.min_weight = first ? e.weight : std::min(counts.min_weight, e.weight);
    first = false;
  }
  return counts;
}

CotanLaplacian assemble_laplacian(std::size_t vertices, const EdgeWeights& weights,
                                  Eigen::VectorXd mass, LaplacianReport report) {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(4 * weights.edges().size());
  for (const auto& e : weights.edges()) {
    if (e.faces == 0) continue;
    // Off-diagonals and diagonals get the same values in the same order: L is exactly
    // symmetric and its rows sum to 0 up to the rounding of the diagonal's sum.
    triplets.emplace_back(e.u, e.v, e.weight);
    triplets.emplace_back(e.v, e.u, e.weight);
    triplets.emplace_back(e.u, e.u, -e.weight);
    triplets.emplace_back(e.v, e.v, -e.weight);
  }
  CotanLaplacian result;
  const auto n = static_cast<Eigen::Index>(vertices);
  result.stiffness.resize(n, n);
  result.stiffness.setFromTriplets(triplets.begin(), triplets.end());
  result.stiffness.makeCompressed();

  const EdgeCounts counts = count_edges(weights);
  report.vertices = vertices;
  report.isolated_vertices = static_cast<std::size_t>(std::count(mass.begin(), mass.end(), 0.0));
  report.edges = counts.edges;
  report.boundary_edges = counts.boundary_edges;
  report.negative_weights_after = counts.negative_interior;
  report.negative_boundary_weights = counts.negative_boundary;
  report.min_weight_after = counts.min_weight;
  result.mass = std::move(mass);
  result.report = std::move(report);
  return result;
}

}  // namespace texgen::surfaces::laplacian_detail
