#pragma once
// The message import_mesh throws for a file, for the import tests' error checks.

#include <filesystem>
#include <string>

#include "texgen/core/error.hpp"
#include "texgen/surfaces/io/import.hpp"

namespace texgen::surfaces::testing {

/// What import_mesh(path) throws (core::Error::what()), or "(no error)" when it succeeds.
inline std::string import_error_of(const std::filesystem::path& path) {
  try {
    import_mesh(path);
  } catch (const core::Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace texgen::surfaces::testing
