#pragma once
/// \file
/// The spectral radius of a Laplacian, for the explicit time-step limit of diffusion:
/// forward Euler on du/dt = D M⁻¹ L u is stable for dt < 2 / (D · λmax).

#include "texgen/surfaces/laplacian/laplacian.hpp"

namespace texgen::surfaces {

/// Safety factor applied to the power-iteration Rayleigh quotient by
/// estimate_max_eigenvalue().
inline constexpr double kMaxEigenvalueSafetyFactor = 1.05;

/// An upper estimate of λmax, the largest eigenvalue of -M⁻¹L (units: 1 / object units²
/// for the cotan operator). Runs `iterations` (>= 1, default 30) steps of power iteration
/// on the symmetric form A = M^{-1/2} (-L) M^{-1/2} restricted to the vertices with
/// mass > 0, from a fixed pseudo-random start vector (deterministic), and returns
///   min(kMaxEigenvalueSafetyFactor · Rayleigh quotient, Gershgorin bound of A).
/// The Rayleigh quotient is a lower bound of λmax that rises towards it with every step; the
/// factor 1.05 covers the remaining gap. Measured with 30 steps, against the 5000-step quotient:
/// 2.7-5.0% above it on icospheres, jittered icospheres and grids of 162-10,242 vertices
/// (the unit tests check 0-10% above the dense value on small meshes). The gap after a fixed
/// number of steps grows with the mesh: on much larger meshes pass more iterations (60
/// steps: 4.2-5.0% above on the same meshes). The Gershgorin bound max_i (A_ii + Σ_{j≠i}
/// |A_ij|) is a guaranteed upper bound, so the result never exceeds it. 0 when no vertex has
/// mass. Throws core::Error when `iterations` < 1 or the sizes of stiffness and mass disagree.
/// Serial, deterministic; cost: `iterations` sparse products.
double estimate_max_eigenvalue(const CotanLaplacian& laplacian, int iterations = 30);

}  // namespace texgen::surfaces
