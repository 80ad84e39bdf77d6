#pragma once
// Running the Khronos glTF-Validator (npm package gltf-validator, installed by
// scripts/setup.sh into tests/tools/gltf-validator) from tests.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>

#include <gtest/gtest.h>

namespace texgen::surfaces::testing::gltf_validator {

inline const std::filesystem::path kValidatorDir =
    std::filesystem::path(TEXGEN_SOURCE_DIR) / "tests" / "tools" / "gltf-validator";

struct CommandResult {
  int exit_code = -1;
  std::string output;
};

inline CommandResult run(const std::string& command) {
  CommandResult result;
  std::FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) {
    result.output.append(buffer.data(), n);
  }
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

inline std::string quoted(const std::filesystem::path& path) {
  return "'" + path.string() + "'";
}

/// Fails the test (with what to do) unless node and the validator package are installed.
inline ::testing::AssertionResult validator_installed() {
  if (run("node --version").exit_code != 0) {
    return ::testing::AssertionFailure()
           << "node is not installed: run scripts/setup.sh (installs nodejs, npm and the "
              "glTF-Validator)";
  }
  if (!std::filesystem::exists(kValidatorDir / "node_modules" / "gltf-validator")) {
    return ::testing::AssertionFailure()
           << "the glTF-Validator is not installed in " << kValidatorDir
           << ": run scripts/setup.sh (npm ci --prefix tests/tools/gltf-validator)";
  }
  return ::testing::AssertionSuccess();
}

struct Counts {
  int errors = -1, warnings = -1;
};

/// The validator's summary line for `file` ("<file>: errors N warnings N ...").
inline Counts counts_for(const std::string& output, const std::filesystem::path& file) {
  const std::regex line(
      std::regex_replace(file.string(), std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
      R"(: errors (\d+) warnings (\d+))");
  std::smatch match;
  Counts counts;
  if (std::regex_search(output, match, line)) {
    counts.errors = std::stoi(match[1]);
    counts.warnings = std::stoi(match[2]);
  }
  return counts;
}

}  // namespace texgen::surfaces::testing::gltf_validator
