#pragma once
/// \file
/// Help text for the solid patterns, generated from procedural::solid_patterns().

#include <string>
#include <vector>

#include "texgen/procedural/solid.hpp"

namespace texgen::cli {

/// The pattern named `name`, or null.
const procedural::PatternInfo* find_pattern(const std::string& name);

/// "marble, granite, ...": every pattern name, in order.
std::string pattern_names();

/// One line per pattern: "  marble    veined marble: ...".
std::string pattern_summary();

/// A pattern's description and, for each parameter, its kind, range, unit, default and
/// description.
std::string pattern_details(const procedural::PatternInfo& pattern);

/// pattern_details() of every pattern, then the shipped preset names.
std::string all_pattern_details();

/// "a, b, ...": the names of `catalog`, in order.
std::string catalog_names(const std::vector<procedural::PatternInfo>& catalog);
/// One line per entry of `catalog`: "  name    description".
std::string catalog_summary(const std::vector<procedural::PatternInfo>& catalog);
/// pattern_details() of every entry of `catalog`, then `presets` (shipped preset names).
std::string catalog_details(const std::vector<procedural::PatternInfo>& catalog,
                            const std::vector<std::string>& presets);

}  // namespace texgen::cli
