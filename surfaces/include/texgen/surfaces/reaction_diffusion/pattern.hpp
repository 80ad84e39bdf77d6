#pragma once
/// \file
/// A grown pattern: a per-cell value t in [0, 1] (the shown species normalised over the
/// domain, or a cascade's composition) plus what the growth did, and how t becomes colour
/// and height (the system's ramp and relief).

#include <cstdint>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "texgen/surfaces/reaction_diffusion/simulate.hpp"
#include "texgen/surfaces/reaction_diffusion/stability.hpp"
#include "texgen/surfaces/reaction_diffusion/system.hpp"

namespace texgen::surfaces::rd {

/// What growing a system on a domain produced.
struct GrownPattern {
  std::vector<float> t;              ///< per cell, in [0, 1], finite
  Concentrations state;              ///< final concentrations (the last stage's)
  std::vector<std::uint8_t> frozen;  ///< cascade: cells frozen at the hand-over (else empty)
  Stability stability;               ///< linear theory of the (first) stage
  double wavelength = 0.0;           ///< predicted λ, pattern units
  nlohmann::json pilot;              ///< the pilot run that measured λ (Gray-Scott), else null
  /// With varying parameters: the shortest and longest λ over their ranges (else 0, 0).
  std::pair<double, double> wavelength_range{0.0, 0.0};
  std::vector<StepReport> stages;  ///< one per stage
  nlohmann::json to_json() const;  ///< stability, λ and the stage reports
};

/// Grows `system` on the domain `op` (cells at `positions`, pattern units): the initial state,
/// every stage, and t. `progress` advances by 1000 per stage. Varying parameters take their
/// per-cell values from the positions, `mean_curvature` (per cell |H|; meshes) and `tile`
/// (> 0: a periodic square of that edge, where maps cover the tile; variation.hpp). Throws
/// core::Error for a system with no Turing instability at some end of its ranges (saying
/// which condition fails; Gray-Scott: when its pilot run grows no pattern), or a blow-up
/// that cannot be recovered from.
GrownPattern grow_pattern(const System& system, const DiffusionOperator& op,
                          const std::vector<Eigen::Vector3d>& positions, int threads,
                          core::Progress& progress, const std::vector<double>& mean_curvature = {},
                          double tile = 0.0);

/// The predicted wavelength of `system`, pattern units: linear theory's fastest-growing
/// mode, or, for Gray-Scott (whose spots and stripes grow from finite perturbations of a
/// linearly stable state), the one a pilot run measures (pilot_wavelength.hpp). Throws
/// core::Error when the system has no Turing instability, or (Gray-Scott) grows no pattern.
double predicted_wavelength(const System& system, Stability* stability = nullptr);

/// The shortest and longest λ of a stage (the first, or a cascade's second) over the ends of
/// its varying parameters' ranges (both predicted_wavelength()'s without variations).
/// Throws as predicted_wavelength() does, naming the end that fails.
std::pair<double, double> wavelength_range(const System& system, bool second_stage);

/// The wavelength the simulation must resolve, pattern units: the shortest λ of the first
/// stage over its varying ranges or, for a cascade, the shorter of its two stages' (the finer
/// stage grows on the same cells).
double resolution_wavelength(const System& system);

}  // namespace texgen::surfaces::rd
