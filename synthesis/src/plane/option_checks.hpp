#pragma once
// Internal: the option checks plane and surface synthesis share (one wording for both).

#include <string>

#include "texgen/core/error.hpp"
#include "texgen/synthesis/exemplar/exemplar.hpp"

namespace texgen::synthesis::detail {

/// Throws core::Error("<kind> option <name>", ...) unless low <= value <= high.
inline void check_option_range(const std::string& kind, const std::string& name, double value,
                               double low, double high) {
  if (!(value >= low && value <= high)) {
    throw core::Error(kind + " option " + name, "it is " + std::to_string(value) +
                                                    "; give a value in [" + std::to_string(low) +
                                                    ", " + std::to_string(high) + "]");
  }
}

/// The neighbourhood edge: odd, 3..15, and no larger than the exemplar.
inline void check_neighbourhood(const std::string& kind, const Exemplar& exemplar,
                                int neighbourhood) {
  check_option_range(kind, "neighbourhood", neighbourhood, 3, 15);
  if (neighbourhood % 2 == 0) {
    throw core::Error(kind + " option neighbourhood", "it is " + std::to_string(neighbourhood) +
                                                          "; give an odd edge (3, 5, 7 ...)");
  }
  if (exemplar.width() < neighbourhood || exemplar.height_px() < neighbourhood) {
    const std::string edge = std::to_string(neighbourhood);
    throw core::Error("exemplar '" + exemplar.name + "'",
                      "it is " + std::to_string(exemplar.width()) + "x" +
                          std::to_string(exemplar.height_px()) + ", smaller than the " + edge +
                          "x" + edge +
                          " neighbourhood; give a larger exemplar or a smaller neighbourhood");
  }
}

}  // namespace texgen::synthesis::detail
