// solid_patterns() and make_solid(): the table of patterns and the checked entry point.

#include <cmath>

#include "pattern_catalog.h"
#include "solid_format.h"
#include "texgen/core/error.hpp"
#include "texgen/procedural/solid.hpp"

namespace texgen::procedural {
namespace {

struct PatternEntry {
  PatternInfo info;
  solid_impl::PatternFactory make;
};

const std::vector<PatternEntry>& pattern_table() {
  static const std::vector<PatternEntry> table = {
      {solid_impl::marble_info(), &solid_impl::make_marble},
      {solid_impl::granite_info(), &solid_impl::make_granite},
      {solid_impl::wood_info(), &solid_impl::make_wood},
      {solid_impl::cells_info(), &solid_impl::make_cells},
      {solid_impl::clouds_info(), &solid_impl::make_clouds},
  };
  return table;
}

}  // namespace

const std::vector<PatternInfo>& solid_patterns() {
  static const std::vector<PatternInfo> patterns = [] {
    std::vector<PatternInfo> infos;
    for (const PatternEntry& entry : pattern_table()) infos.push_back(entry.info);
    return infos;
  }();
  return patterns;
}

std::unique_ptr<core::Field> make_solid(const std::string& name, const nlohmann::json& parameters,
                                        const SolidOptions& options) {
  if (!(std::isfinite(options.tile_period) && options.tile_period >= 0.0)) {
    throw core::Error("solid:" + name + " tile period",
                      solid_impl::format_number(options.tile_period) +
                          " is invalid; expected 0 (aperiodic) or a period > 0 in object units");
  }
  for (const PatternEntry& entry : pattern_table()) {
    if (entry.info.name != name) continue;
    solid_impl::ParameterReader reader(entry.info, parameters);
    return entry.make(reader, options);
  }
  std::string valid;
  for (const PatternEntry& entry : pattern_table()) {
    valid += (valid.empty() ? "" : ", ") + entry.info.name;
  }
  throw core::Error("solid pattern \"" + name + "\"", "unknown; valid patterns: " + valid);
}

namespace solid_impl {

nlohmann::json manifest_parameters(const ParameterReader& parameters, const SolidOptions& options) {
  nlohmann::json manifest = parameters.values();
  manifest["seed"] = options.seed;
  manifest["tile_period"] = options.tile_period;
  manifest["tiling_adjustments"] = parameters.adjustments();
  return manifest;
}

}  // namespace solid_impl
}  // namespace texgen::procedural
