#pragma once
/// \file
/// An anisotropic diffusion operator: the linear-FEM stiffness of div(D ∇u) with a diffusion
/// tensor per face, for patterns that stretch along a direction field (stripes along
/// curvature lines, scales along a flow).

#include <span>

#include <glm/vec3.hpp>

#include "texgen/surfaces/laplacian/laplacian.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces {

/// Builds K_ij = -Σ_f area_f ∇φ_iᵀ D_f ∇φ_j (φ the piecewise-linear hat functions; the same
/// sign convention as the cotan stiffness: off-diagonal weights, diagonal = -row sum, so
/// div(D ∇u) ≈ M⁻¹ K u) with the per-face tensor
///   D_f = along · t tᵀ + across · (I - t tᵀ - n nᵀ),
/// n the unit face normal and t = face_directions[f] projected onto the face plane and
/// normalised. A direction that is zero, not finite, or (nearly) along the normal (its
/// projection shorter than 1e-12 of its length) makes the face isotropic with diffusivity
/// (along + across) / 2. With along = across = 1 this is the cotan stiffness of the mesh's
/// own triangles (build_cotan_laplacian() with intrinsic_delaunay = false), up to rounding.
///
/// `face_directions`: one vector per face handle index (size mesh.n_faces(), object space,
/// any length). `along`, `across`: diffusivities along and across t, finite and >= 0
/// (object units² per unit time when the stiffness is used with the mass for a time step).
/// Mass: the lumped mixed-Voronoi area as in build_cotan_laplacian(). No flips are made (an
/// intrinsic flip does not remove anisotropic negative weights in general): negative
/// off-diagonal weights are counted in the report (before = after). Degenerate, deleted
/// faces and deleted vertices are treated as in build_cotan_laplacian(). Throws core::Error
/// on a wrong direction count, a bad diffusivity or a live face on a deleted vertex.
CotanLaplacian build_anisotropic_laplacian(const TriMesh& mesh,
                                           std::span<const glm::dvec3> face_directions,
                                           double along, double across);

}  // namespace texgen::surfaces
