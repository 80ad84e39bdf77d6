#pragma once
/// \file
/// A grown pattern: a per-cell value t in [0, 1] (the shown species normalised over the
/// domain, or a cascade's composition) plus what the growth did, and how t becomes colour
/// and height (the system's ramp and relief).

#include <cstdint>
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
  std::vector<StepReport> stages;    ///< one per stage
  nlohmann::json to_json() const;    ///< stability, λ and the stage reports
};

/// Grows `system` on the domain `op` (cells at `positions`, pattern units): the initial state,
/// every stage, and t. `progress` advances by 1000 per stage. Throws core::Error for a system
/// with no Turing instability (saying which condition fails; Gray-Scott excepted: its
/// patterns grow from finite perturbations), or a blow-up that cannot be recovered from.
GrownPattern grow_pattern(const System& system, const DiffusionOperator& op,
                          const std::vector<Eigen::Vector3d>& positions, int threads,
                          core::Progress& progress);

/// The predicted wavelength of `system`, pattern units: linear theory's fastest-growing
/// mode, or, for Gray-Scott (whose spots and stripes grow from finite perturbations of a
/// linearly stable state), 2π·sqrt(Db / (F + k))·2, the length over which b decays, doubled
/// (a spot and its gap). Throws core::Error when the system has no Turing instability.
double predicted_wavelength(const System& system, Stability* stability = nullptr);

/// The wavelength the simulation must resolve, pattern units: predicted_wavelength() of the
/// first stage or, for a cascade, the shorter of its two stages' (the finer stage grows on the
/// same cells).
double resolution_wavelength(const System& system);

}  // namespace texgen::surfaces::rd
