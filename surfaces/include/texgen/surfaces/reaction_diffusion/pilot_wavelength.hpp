#pragma once
/// \file
/// The wavelength of a reaction measured by a short pilot run, for systems whose patterns
/// linear theory cannot predict: Gray-Scott's spots, worms and labyrinths grow from finite
/// perturbations of a linearly stable state, so no growing mode names their scale. The
/// pilot grows the reaction on a small periodic grid from its usual seeded start and reads
/// the pattern's scale off the radially averaged power spectrum.

#include <string>

#include <nlohmann/json.hpp>

#include "texgen/surfaces/reaction_diffusion/system.hpp"

namespace texgen::surfaces::rd {

/// What the pilot run measured.
struct PilotWavelength {
  double wavelength = 0.0;  ///< pattern units: the spectrum's peak, 0 when no pattern formed
  double estimate = 0.0;    ///< the length scale the pilot was sized by, 4π·sqrt(Db/(F+k))
  int cells = 0;            ///< pilot grid edge, cells
  double domain = 0.0;      ///< pilot grid edge, pattern units
  double time = 0.0;        ///< time units simulated
  double contrast = 0.0;    ///< standard deviation of b at the end (≈ 0: no pattern)
  /// Empty when a pattern formed, else why not, in words.
  std::string failure;
  nlohmann::json to_json() const;
};

/// Runs the pilot for `reaction` (any model; used for Gray-Scott): a 64 × 64 periodic grid
/// of 8 cells per estimated length, 8 estimated lengths across, seeded as initial_state()
/// seeds it (fixed seed), stepped explicitly for up to 6000 time units or to steady state.
/// Deterministic and thread-count independent; memoised per reaction (the same parameters
/// cost one pilot per process). Never throws for parameters that make no pattern: read
/// `failure`.
PilotWavelength measure_pilot_wavelength(const Reaction& reaction);

}  // namespace texgen::surfaces::rd
