#pragma once
/// \file
/// Solid textures (marble, granite, wood, cells, clouds): pure functions of object-space
/// position and footprint, built from the noise API, exposed as core::Field.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "texgen/core/field.hpp"
#include "texgen/procedural/parameters.hpp"
#include "texgen/procedural/presets.hpp"

namespace texgen::procedural {

/// Every solid pattern, in a stable order.
const std::vector<PatternInfo>& solid_patterns();

/// How a solid texture is instantiated beyond its own parameters.
struct SolidOptions {
  std::uint64_t seed = 0;  ///< noise seed, any 64-bit value; default 0
  /// > 0: the texture is exactly periodic in x and y with this period (object units), so
  /// a tile of that extent wraps seamlessly. 0 = aperiodic. Default 0.
  /// To be periodic, every noise frequency is rounded to the nearest non-zero whole number
  /// of cycles per period and lacunarities to the nearest integer >= 2; marble's vein wave
  /// vector (vein_frequency * direction) gets whole cycles along x and y (possibly 0); wood
  /// measures its distance to the axis with periodic chords (the axis must then be along
  /// x, y or z) and rounds its grain stretch. parameters() records the effective values and,
  /// under "tiling_adjustments", what was requested. x and y are wrapped into [0, period)
  /// before evaluation, so p and p + k * period give the same bits whenever p + k * period
  /// is itself exact in double precision.
  double tile_period = 0.0;
};

/// Builds pattern `name` with `parameters` (a JSON object; missing keys take defaults).
/// Throws core::Error for an unknown pattern (listing the valid ones), an unknown key
/// (listing the valid keys), a wrong type or an out-of-range value (stating the range).
/// The returned field's parameters() holds every parameter (defaults filled in, effective
/// values after tiling adjustments), plus "seed", "tile_period" and "tiling_adjustments".
std::unique_ptr<core::Field> make_solid(const std::string& name, const nlohmann::json& parameters,
                                        const SolidOptions& options);

/// A solid preset file: `{"pattern": "...", "seed": N (optional), "parameters": {...}}`.
using SolidPreset = Preset;

/// Checks the preset form (not the parameters: make_solid does). `context` names the source
/// in errors. Throws core::Error.
SolidPreset parse_solid_preset(const nlohmann::json& preset, const std::string& context);

/// Folder of the presets shipped with texgen: core::data_directory("presets/solid") (copied
/// from procedural/presets by the build and by `cmake --install`).
std::filesystem::path solid_preset_directory();

/// Names of the shipped presets ("marble-white", ...), sorted; file stems in
/// solid_preset_directory().
std::vector<std::string> solid_preset_names();

/// Loads `name_or_path`: an existing file path, or else a shipped preset name such as
/// "marble-white" (".json" optional). Throws core::Error for an unreadable file, invalid
/// JSON or form, or an unknown name (listing the shipped ones).
SolidPreset load_solid_preset(const std::string& name_or_path);

}  // namespace texgen::procedural
