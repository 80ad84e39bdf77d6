#include "texgen/surfaces/laplacian/cotan_laplacian.hpp"

#include <utility>

#include "laplacian/assembly.hpp"
#include "laplacian/intrinsic_triangulation.hpp"

namespace texgen::surfaces {

namespace {
/// Flips allowed per edge before giving up (Delaunay flipping terminates, this is a guard).
constexpr std::size_t kFlipsPerEdge = 50;
}  // namespace

CotanLaplacian build_cotan_laplacian(const TriMesh& mesh, const LaplacianOptions& options) {
  using namespace laplacian_detail;
  IntrinsicTriangulation t = make_intrinsic_triangulation(mesh);
  LaplacianReport report;
  report.method = options.intrinsic_delaunay ? "cotan_intrinsic_delaunay" : "cotan";
  report.faces = t.used_faces;
  report.degenerate_faces = t.degenerate_faces;

  EdgeWeights weights = cotan_weights(t);
  report.negative_weights_before = count_edges(weights).negative_interior;
  if (options.intrinsic_delaunay) {
    const std::size_t used_edges = count_edges(weights).edges;
    report.flips = flip_to_delaunay(t, kFlipsPerEdge * used_edges, report.flip_cap_reached);
    weights = cotan_weights(t);
  }
  // The total area does not change with flips (the metric is the same), but its
  // mixed-Voronoi split does: the masses come from the final triangulation.
  Eigen::VectorXd mass = vertex_masses(t);
  return assemble_laplacian(t.vertex_count, weights, std::move(mass), std::move(report));
}

}  // namespace texgen::surfaces
