#pragma once
/// \file
/// Synthesis controls by name, as `--set key=value` and manifests spell them.

#include <string>

#include <nlohmann/json.hpp>

#include "texgen/synthesis/plane/synthesize.hpp"
#include "texgen/synthesis/transfer/synthesized_maps.hpp"

namespace texgen::synthesis {

/// Every named control: plane options plus the placement's relief.
struct SynthesisSettings {
  PlaneOptions plane;
  double relief = 2.0;  ///< height amplitude in texels (MapPlacement::relief)
};

/// `settings` with every key of `values` (a JSON object) applied: neighbourhood, levels,
/// iterations, jitter, jitter_block, occurrence_weight (numbers) and relief. Throws
/// core::Error naming an unknown key (and listing the known ones) or a value of the wrong
/// type; ranges are checked by check_plane_options.
SynthesisSettings apply_settings(SynthesisSettings settings, const nlohmann::json& values);

/// The settings as JSON (for the manifest), seed and size excluded.
nlohmann::json settings_json(const SynthesisSettings& settings);

/// One line per key: name, default, range, meaning (for --help).
std::string describe_settings();

}  // namespace texgen::synthesis
