#pragma once
// Internal: what the direction field needs per vertex (frame, area) and per edge (cotan
// weight, frame rotation), and the per-vertex curvature tensor for the curvature guide.

#include <complex>
#include <vector>

#include <glm/vec3.hpp>

#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces::detail {

struct FieldVertices {
  std::vector<glm::dvec3> normal, e1, e2;  ///< unit normal and reference frame per vertex
  std::vector<double> area;                ///< a third of the incident faces' area
  std::vector<bool> active;                ///< not deleted and used by a live face
};

struct FieldEdge {
  int i = 0, j = 0;
  double weight = 0.0;  ///< cotan weight, clamped positive
  double angle = 0.0;   ///< ψ_ij: angle of j's e1, carried to i, in i's frame
};

FieldVertices field_vertices(const TriMesh& mesh);
std::vector<FieldEdge> field_edges(const TriMesh& mesh, const FieldVertices& vertices);

/// The shape operator [a b; b c] at each vertex, in its frame (Rusinkiewicz 2004's per-face
/// fit, averaged over the faces around each vertex by area).
struct VertexCurvature {
  /// (a - c) + 2ib = (κ1 - κ2) e^{2iθ1}, θ1 the direction of greatest curvature.
  std::vector<std::complex<double>> anisotropy;
  std::vector<double> mean;  ///< (a + c) / 2 = (κ1 + κ2) / 2
};
VertexCurvature vertex_curvature(const TriMesh& mesh, const FieldVertices& vertices);

}  // namespace texgen::surfaces::detail
