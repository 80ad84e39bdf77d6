#pragma once
/// \file
/// The cotangent Laplacian (Pinkall–Polthier 1993) with the lumped mixed-Voronoi mass
/// (Meyer, Desbrun, Schröder, Barr 2003), optionally on the intrinsic Delaunay
/// triangulation of the mesh (Fisher et al. 2006, Bobenko–Springborn 2007) so that every
/// interior weight is >= 0 (a maximum principle for diffusion: no new extrema from the
/// operator itself).

#include "texgen/surfaces/laplacian/laplacian.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces {

/// How build_cotan_laplacian() builds the operator.
struct LaplacianOptions {
  /// Flip non-Delaunay interior edges intrinsically before building (default true). The
  /// vertices and the surface's metric stay the same; only which pairs of vertices are
  /// coupled changes. false = the plain cotan operator of the mesh's own triangles.
  bool intrinsic_delaunay = true;
};

/// Builds the cotan stiffness and the mixed-Voronoi mass of `mesh` (see CotanLaplacian):
/// w_ij = (cot α_ij + cot β_ij) / 2 over the one or two faces of edge ij, computed from
/// edge lengths only (law of cosines, Heron's area), so the same formulas serve the mesh and
/// its intrinsic triangulation. With `options.intrinsic_delaunay`, interior edges with
/// cot α + cot β < 0 are flipped in an intrinsic copy of the connectivity (new diagonal
/// lengths by unfolding the two triangles into the plane) until none is left or 50 × edges
/// flips were made (report.flip_cap_reached). Boundary edges are never flipped; their
/// negative weights are counted in report.negative_boundary_weights.
///
/// Degenerate faces (area not finite or <= 1e-12 · longest edge²) are skipped and counted,
/// so L and mass are always finite. Deleted faces are respected: they are skipped as if
/// absent (not counted as degenerate). Deleted vertices get mass 0 and an empty row; a live
/// face on a deleted vertex is refused with core::Error. Isolated vertices get mass 0 and an
/// empty row (see laplacian.hpp on mass 0). Serial and deterministic.
CotanLaplacian build_cotan_laplacian(const TriMesh& mesh, const LaplacianOptions& options = {});

}  // namespace texgen::surfaces
