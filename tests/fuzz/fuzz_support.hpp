#pragma once
// Shared by the libFuzzer harnesses: a private scratch folder for readers that take a path,
// and the one failure a reader may report for bad input (core::Error). Anything else that
// escapes a reader (another exception type, a crash, a sanitizer report, a leak) is a
// finding: libFuzzer stops and saves the input.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

#include "texgen/core/error.hpp"

namespace texgen::fuzz {

/// This process's scratch folder (created on first use, removed at exit).
inline const std::filesystem::path& scratch_folder() {
  static const std::filesystem::path folder = [] {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("texgen-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(scratch_folder(), ignored);
    });
    return path;
  }();
  return folder;
}

/// Writes the input to `scratch_folder() / name` and returns that path.
inline std::filesystem::path write_input(const std::uint8_t* data, std::size_t size,
                                         std::string_view name) {
  const std::filesystem::path path = scratch_folder() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) std::abort();  // the harness itself failed: not a finding in the reader
  return path;
}

/// Runs `read`, accepting a core::Error (the reader refused the input, as it should).
template <class Read>
void expect_success_or_error(Read&& read) {
  try {
    read();
  } catch (const core::Error&) {
  }
}

}  // namespace texgen::fuzz
