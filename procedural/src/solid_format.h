#pragma once
// Number formatting for error messages and parameter documentation.

#include <cstdio>
#include <string>

namespace texgen::procedural::solid_impl {

/// Shortest readable form of `value` ("%g", 6 significant digits), e.g. 1.5, 1e-06.
inline std::string format_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

}  // namespace texgen::procedural::solid_impl
