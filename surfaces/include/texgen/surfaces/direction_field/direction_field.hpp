#pragma once
/// \file
/// Smooth tangent direction fields on a mesh: per vertex a unit tangent direction, N-fold
/// symmetric (N = 1: a direction; 2: a line; 4: a cross), following a guide (an object-space
/// axis projected onto the surface, or the directions of least principal curvature) where
/// the guide is strong and smooth elsewhere. Solved as the smoothest N-RoSy field with soft
/// alignment (Knöppel et al. 2013 style): unknowns z_i = e^{iNθ_i} in a frame per vertex,
/// minimising Σ_edges w_ij |z_i - r_ij z_j|² + μ Σ_i A_i c_i |z_i - g_i|² with r_ij the
/// rotation that carries vertex j's frame to i's along the edge (minimal rotation between
/// the vertex normals), w_ij cotan weights (clamped positive), A_i vertex areas, g_i the
/// guide and c_i its confidence. One sparse Hermitian solve (Eigen's Cholesky).
/// Texture synthesis on surfaces orients the exemplar's up (+v) along it; anisotropic
/// reaction-diffusion can diffuse along it.

#include <cstddef>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json_fwd.hpp>

#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces {

/// What a direction field aligns to.
enum class DirectionGuide {
  axis,       ///< DirectionFieldOptions::axis projected onto each tangent plane
  curvature,  ///< the direction of least principal curvature (along ridges and cylinders)
};

/// "axis" or "curvature" -> the guide; throws core::Error listing the valid names.
DirectionGuide parse_direction_guide(const std::string& name);
const char* direction_guide_name(DirectionGuide guide);

/// How build_direction_field() works.
struct DirectionFieldOptions {
  DirectionGuide guide = DirectionGuide::axis;
  /// Object-space direction followed with DirectionGuide::axis (any length > 0, finite).
  /// Confidence is the squared length of its projection (1 where the axis lies in the
  /// tangent plane, 0 where it is along the normal: there the field is smoothed in).
  /// Default +Y (up).
  glm::dvec3 axis{0.0, 1.0, 0.0};
  /// Rotational symmetry N: 1, 2, 4 or 6. Default 1.
  int symmetry = 1;
  /// Length over which the guide is smoothed, as a fraction of the bounding-box diagonal:
  /// μ = 1 / (smoothing · diagonal)². Default 0.05; range (0, 10].
  double smoothing = 0.05;
};

/// The field and what the solve found.
struct DirectionField {
  /// Per vertex index (OpenMesh idx()): a unit vector perpendicular to the vertex normal,
  /// one of the N equivalent directions, chosen so that neighbours agree where the field
  /// allows (a breadth-first combing); (0,0,0) for a deleted or isolated vertex.
  std::vector<glm::dvec3> direction;
  int symmetry = 1;
  DirectionGuide guide = DirectionGuide::axis;
  /// Vertices whose guide confidence exceeds 0.5.
  std::size_t guided_vertices = 0;
  /// True when the guide was nowhere usable (a curvature guide on a plane or a sphere) and
  /// the +Y axis guided the field instead.
  bool fell_back_to_axis = false;
  /// Faces around which the field turns (index ≠ 0), and the sum of the indices (in whole
  /// turns; Poincaré-Hopf: the Euler characteristic on a closed surface).
  std::size_t singular_faces = 0;
  double index_sum = 0.0;
  /// Mean over edges of |z_i - r_ij z_j|² / 4, in [0, 1]: 0 for a parallel field.
  double roughness = 0.0;
  nlohmann::json to_json() const;  ///< every field above except `direction`
};

/// Builds the field on `mesh` (needs vertex normals, as every TriMesh here has). Throws
/// core::Error (subject "direction field") for bad options or a mesh without faces.
/// Deterministic (no threads, no randomness).
DirectionField build_direction_field(const TriMesh& mesh, const DirectionFieldOptions& options);

}  // namespace texgen::surfaces
