#pragma once
/// \file
/// Solid textures (marble, granite, wood, cells, clouds): pure functions of object-space
/// position and footprint, built from the noise API, exposed as core::Field.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "texgen/core/field.hpp"

namespace texgen::procedural {

/// Documentation of one pattern parameter: shown by `--help`, checked by make_solid.
struct ParameterInfo {
  std::string name;         ///< key in presets and `--set k=v`
  std::string unit;         ///< e.g. "object units", "cycles/unit", "" for unitless
  std::string description;  ///< one line
  nlohmann::json default_value;
  double min = 0.0;  ///< inclusive range for numbers (ignored for strings / ramps)
  double max = 0.0;
};

/// A solid pattern and its parameters.
struct PatternInfo {
  std::string name;         ///< "marble", "granite", ...
  std::string description;  ///< one line
  std::vector<ParameterInfo> parameters;
};

/// Every solid pattern, in a stable order.
const std::vector<PatternInfo>& solid_patterns();

/// How a solid texture is instantiated beyond its own parameters.
struct SolidOptions {
  std::uint64_t seed = 0;  ///< noise seed, any 64-bit value; default 0
  /// > 0: the texture is exactly periodic in x and y with this period (object units), so
  /// a tile of that extent wraps seamlessly. 0 = aperiodic. Default 0.
  double tile_period = 0.0;
};

/// Builds pattern `name` with `parameters` (a JSON object; missing keys take defaults).
/// Throws core::Error for an unknown pattern (listing the valid ones), an unknown key
/// (listing the valid keys), a wrong type or an out-of-range value (stating the range).
std::unique_ptr<core::Field> make_solid(const std::string& name,
                                        const nlohmann::json& parameters,
                                        const SolidOptions& options);

}  // namespace texgen::procedural
