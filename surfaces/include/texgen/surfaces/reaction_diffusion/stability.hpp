#pragma once
/// \file
/// Linear (Turing) stability of a reaction's homogeneous steady state: the growth rate of a
/// perturbation of wavenumber k is the largest real part of the eigenvalues of J - k²D
/// (J the reaction Jacobian, D = diag(Da, Db)); the fastest-growing k predicts the pattern's
/// wavelength λ = 2π / k.

#include <string>

#include <nlohmann/json.hpp>

#include "texgen/surfaces/reaction_diffusion/system.hpp"

namespace texgen::surfaces::rd {

/// What linear theory says about one reaction.
struct Stability {
  bool has_steady_state = false;  ///< a homogeneous state with positive concentrations
  double a = 0.0, b = 0.0;        ///< that state
  double fa = 0.0, fb = 0.0, ga = 0.0, gb = 0.0;  ///< its Jacobian ∂(f, g)/∂(a, b)
  bool stable_without_diffusion = false;          ///< tr J < 0 and det J > 0
  bool turing_unstable = false;                   ///< some k > 0 grows: a pattern forms from noise
  double wavenumber = 0.0;                        ///< fastest-growing k, radians per pattern unit
  double growth_rate = 0.0;                       ///< its growth rate, 1 / time unit
  double wavelength = 0.0;                        ///< 2π / wavenumber, pattern units (0 when none)
  /// Empty when turing_unstable; otherwise which condition fails, in words.
  std::string failure;
  nlohmann::json to_json() const;
};

/// Analyses `reaction` (with Turk's mean β). Never throws; read `failure`.
Stability analyse_stability(const Reaction& reaction);

/// Growth rate at squared wavenumber `k2` (radians² per pattern unit²) about `state`.
double growth_rate(const Stability& state, const Reaction& reaction, double k2);

/// The spherical-harmonic degree l ≥ 1 whose eigenvalue l(l+1)/R² grows fastest on a sphere
/// of radius `radius` (pattern units): the degree a pattern on that sphere should show.
int dominant_sphere_degree(const Stability& state, const Reaction& reaction, double radius);

/// Area of one spot of a hexagonal spot pattern of wavelength λ: (2/√3)·λ² ≈ 1.155·λ².
inline double hexagonal_spot_area(double wavelength) {
  return 1.1547005383792515 * wavelength * wavelength;
}

}  // namespace texgen::surfaces::rd
