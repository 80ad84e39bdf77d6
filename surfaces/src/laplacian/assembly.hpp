#pragma once
// What both Laplacians share: which faces of a TriMesh are live, per-edge weight
// accumulation (one contribution per face side), and turning edge weights plus vertex masses
// into a CotanLaplacian with its report figures.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "texgen/surfaces/laplacian/laplacian.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces::laplacian_detail {

/// False for a deleted face; throws core::Error when a live face uses a deleted vertex.
bool is_live_face(const TriMesh& mesh, TriMesh::FaceHandle face);

/// Off-diagonal weights per edge slot, summed over the (one or two) faces of each edge.
class EdgeWeights {
 public:
  explicit EdgeWeights(std::size_t edge_slots) : edges_(edge_slots) {}

  /// One face's share `weight` of edge slot `edge` between vertices u and v; `scale` is that
  /// face's weight scale (see weight_is_negative()).
  void add(std::size_t edge, int u, int v, double weight, double scale) {
    Edge& e = edges_[edge];
    e.u = u;
    e.v = v;
    e.weight += weight;
    e.scale += scale;
    ++e.faces;
  }

  struct Edge {
    int u = -1, v = -1;
    double weight = 0.0;
    double scale = 0.0;
    int faces = 0;  ///< 0 = unused slot, 1 = boundary, 2 = interior
  };
  const std::vector<Edge>& edges() const { return edges_; }

 private:
  std::vector<Edge> edges_;
};

/// Edge figures of a set of weights.
struct EdgeCounts {
  std::size_t edges = 0;
  std::size_t boundary_edges = 0;
  std::size_t negative_interior = 0;
  std::size_t negative_boundary = 0;
  double min_weight = 0.0;  ///< over all used edges, 0 when none
};
EdgeCounts count_edges(const EdgeWeights& weights);

/// L from the edge weights (L_ij = w_ij, L_ii = -Σ w_ij) and the mass; fills the report's
/// vertices, isolated_vertices, edges, boundary_edges, negative_weights_after,
/// negative_boundary_weights and min_weight_after (the rest is left as given).
CotanLaplacian assemble_laplacian(std::size_t vertices, const EdgeWeights& weights,
                                  Eigen::VectorXd mass, LaplacianReport report);

}  // namespace texgen::surfaces::laplacian_detail
