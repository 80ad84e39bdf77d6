#pragma once
// An intrinsic triangulation: a copy of a TriMesh's connectivity (halfedge arrays, OpenMesh's
// numbering: halfedges 2e and 2e+1 are edge e) with a length per edge and no positions, so
// edges can be flipped in the surface's own metric (Fisher et al. 2006). Vertices never
// change. It may become a Δ-complex (two edges joining the same pair of vertices), which the
// arrays hold without trouble.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "laplacian/assembly.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces::laplacian_detail {

struct IntrinsicTriangulation {
  std::size_t vertex_count = 0;
  std::vector<int> next;           ///< per halfedge, within its face; -1 when it has none
  std::vector<int> tail;           ///< per halfedge, its from-vertex
  std::vector<int> face;           ///< per halfedge, its face; -1 for boundary/unused
  std::vector<int> face_halfedge;  ///< per face, one halfedge; -1 for unused faces
  std::vector<double> length;      ///< per edge, object units
  std::size_t used_faces = 0;
  std::size_t degenerate_faces = 0;  ///< live faces left out (see is_degenerate())
};

/// The mesh's live, non-degenerate faces with the lengths of its edges. Throws core::Error
/// when a live face uses a deleted vertex.
IntrinsicTriangulation make_intrinsic_triangulation(const TriMesh& mesh);

/// Flips interior edges whose weight is negative until none is left or `max_flips` flips were
/// made. Returns the number of flips; sets `cap_reached` when it stopped at the cap with a
/// non-Delaunay edge still waiting.
std::size_t flip_to_delaunay(IntrinsicTriangulation& t, std::size_t max_flips, bool& cap_reached);

/// The cotan weights (cot of the opposite corner / 2 per face) of every edge slot of `t`.
EdgeWeights cotan_weights(const IntrinsicTriangulation& t);

/// The mixed-Voronoi area of every vertex of `t` (0 for vertices without faces).
Eigen::VectorXd vertex_masses(const IntrinsicTriangulation& t);

}  // namespace texgen::surfaces::laplacian_detail
