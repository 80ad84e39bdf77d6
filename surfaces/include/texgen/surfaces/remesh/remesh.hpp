#pragma once
/// \file
/// Isotropic remeshing to a target edge length (Botsch & Kobbelt 2004): a mesh only as fine
/// as a simulation needs, refined from a coarse input or coarsened from a fine one, with its
/// vertices kept on the input surface.
///
/// Input: any TriMesh. OpenMesh cannot hold a non-manifold edge, so the input is manifold by
/// construction (faces build_surface_mesh() had to split off onto vertex copies come in as
/// separate patches with boundaries of their own). Deleted elements and isolated vertices
/// are dropped. The output has no uvs (halfedge texcoords are not meaningful) and fresh
/// vertex and face normals.

#include <cstddef>

#include <nlohmann/json_fwd.hpp>

#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces {

/// How remesh_to_edge_length() works.
struct RemeshOptions {
  /// Rounds of split, collapse, flip, relax-and-project. Default 5; range [1, 100].
  int iterations = 5;
  /// Refuse a target edge that would need more vertices than this (estimated beforehand by
  /// estimated_remesh_vertices()). Default 2,000,000; must be >= 1.
  std::size_t max_vertices = 2'000'000;
  /// When the input's mean edge is below half the target, first decimate it (quadric error
  /// metric, boundary vertices locked) to about the estimated vertex count, which saves
  /// most of the collapsing. Default on.
  bool decimate_fine_input = true;
  /// "Needlessly fine" above: the input's mean edge is below this fraction of the target.
  /// Default 0.5; range (0, 1]. A hierarchy coarsening a clean mesh by 2x per level passes
  /// 0.75, so decimation (fast) rather than collapsing (slow) does the work.
  double decimate_below = 0.5;
  /// Boundaries are coarsened too: a boundary vertex may collapse along a boundary edge
  /// shorter than 4/5 h onto its neighbour when it lies within boundary_tolerance · h of the
  /// chord that replaces its two boundary edges (so the boundary moves by at most that).
  /// 0 = boundary vertices never collapse (a finely sampled boundary, a scan's hole, stays
  /// as fine as it came: short edges and thin triangles there, and a simulation's explicit
  /// step limit with them). Default 0.5 (features of the boundary below half an edge are not
  /// resolved at that edge length anyway); range [0, 1].
  double boundary_tolerance = 0.5;
};

/// What remesh_to_edge_length() made; for manifests.
struct RemeshReport {
  std::size_t input_vertices = 0;      ///< vertices used by a face in the input
  std::size_t input_faces = 0;         ///< faces in the input (not deleted)
  std::size_t estimated_vertices = 0;  ///< estimated_remesh_vertices() of the input
  std::size_t decimated_vertices = 0;  ///< after the decimation pass; 0 when it did not run
  std::size_t output_vertices = 0;
  std::size_t output_faces = 0;
  double target_edge = 0.0;  ///< h; object units
  double mean_edge = 0.0;    ///< output edge lengths; object units
  double min_edge = 0.0;
  double max_edge = 0.0;
  double fraction_within = 0.0;  ///< fraction of output edges with length in [0.5h, 1.5h]
  int iterations = 0;            ///< rounds run
  double seconds = 0.0;          ///< wall-clock time of the whole call

  /// All fields, keys as the field names.
  nlohmann::json to_json() const;
};

/// The remeshed surface and its report.
struct RemeshResult {
  TriMesh mesh;
  RemeshReport report;
};

/// Vertices a remesh to edge `target_edge` should have: area / (sqrt(3)/4 h^2) / 2
/// (equilateral triangles, two faces per vertex). 0 for a mesh without area; may exceed
/// std::size_t's range only as far as a double goes (the value is a double).
double estimated_remesh_vertices(const TriMesh& mesh, double target_edge);

/// Remeshes a copy of `mesh` so its edges approach `target_edge` (object units, finite,
/// > 0): each round splits edges longer than 4/3 h at their midpoint, collapses edges
/// shorter than 4/5 h where OpenMesh allows it, no edge longer than 4/3 h appears and no
/// face normal flips, flips edges toward valence 6 (4 on the boundary), and moves every
/// interior vertex toward the area-weighted centroid of its one-ring in its tangent plane,
/// then onto the closest point of the original surface.
/// Boundaries keep their shape: boundary vertices never move off the input's boundary (new
/// ones split boundary edges at their midpoints; one collapses only along the boundary,
/// onto a neighbour, within options.boundary_tolerance · h of the chord left behind); there
/// is no feature detection (sharp creases are kept only as far as projection keeps them).
/// Deterministic for any thread count. Throws core::Error (subject "remesh") for a target
/// that is not finite and positive, options out of range, a mesh without faces or area,
/// or a target needing more than options.max_vertices vertices.
RemeshResult remesh_to_edge_length(const TriMesh& mesh, double target_edge,
                                   const RemeshOptions& options = {});

}  // namespace texgen::surfaces
