#pragma once
// The solid patterns: each pattern_<name>.cpp declares its parameters and builds its field.

#include <memory>

#include "solid_parameters.h"
#include "texgen/core/field.hpp"
#include "texgen/procedural/solid.hpp"

namespace texgen::procedural::solid_impl {

/// Builds a pattern's field from validated parameters; may adjust them for tiling.
using PatternFactory = std::unique_ptr<core::Field> (*)(ParameterReader& parameters,
                                                        const SolidOptions& options);

PatternInfo marble_info();
std::unique_ptr<core::Field> make_marble(ParameterReader& parameters, const SolidOptions& options);

PatternInfo granite_info();
std::unique_ptr<core::Field> make_granite(ParameterReader& parameters, const SolidOptions& options);

PatternInfo wood_info();
std::unique_ptr<core::Field> make_wood(ParameterReader& parameters, const SolidOptions& options);

PatternInfo cells_info();
std::unique_ptr<core::Field> make_cells(ParameterReader& parameters, const SolidOptions& options);

PatternInfo clouds_info();
std::unique_ptr<core::Field> make_clouds(ParameterReader& parameters, const SolidOptions& options);

/// The manifest parameters of a field: every pattern parameter's effective value, "seed",
/// "tile_period" and "tiling_adjustments".
nlohmann::json manifest_parameters(const ParameterReader& parameters, const SolidOptions& options);

}  // namespace texgen::procedural::solid_impl
