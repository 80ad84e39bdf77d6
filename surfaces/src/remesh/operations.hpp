#pragma once
// The steps of isotropic remeshing (Botsch & Kobbelt 2004), each on a mesh in place. None
// garbage-collects; deleted elements are skipped by every step.

#include <cstddef>

#include "texgen/surfaces/closest_point/surface_locator.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces::remesh_detail {

/// Splits every edge longer than `high` at its midpoint, new edges included, until none is
/// left. Returns the number of splits.
std::size_t split_long_edges(TriMesh& mesh, double high);

/// Collapses edges shorter than `low` into one endpoint when OpenMesh allows it, no edge
/// longer than `high` appears and no face normal turns by more than 90 degrees. A boundary
/// vertex moves only along a boundary edge, and only when it lies within
/// `boundary_tolerance` of the chord that replaces its two boundary edges (0: never).
/// Returns the number of collapses.
std::size_t collapse_short_edges(TriMesh& mesh, double low, double high, double boundary_tolerance);

/// Flips interior edges where that brings the four vertices' valences closer to 6 (4 on
/// the boundary) and the two new faces keep the orientation. Returns the number of flips.
std::size_t equalize_valences(TriMesh& mesh);

/// Moves each interior vertex toward the area-weighted centroid of its one-ring within its
/// tangent plane, then onto the closest point of `surface`. All vertices move at once
/// (Jacobi), so the result does not depend on the vertex order or thread count.
void relax_and_project(TriMesh& mesh, const SurfaceLocator& surface);

/// Quadric-error decimation to about `target_vertices`, boundary vertices locked.
/// Garbage-collects. Returns the vertex count after.
std::size_t decimate_to(TriMesh& mesh, std::size_t target_vertices);

/// Total area of the faces that are not deleted.
double surface_area(const TriMesh& mesh);

/// Mean length of the edges that are not deleted (0 without edges).
double mean_edge_length(const TriMesh& mesh);

}  // namespace texgen::surfaces::remesh_detail
