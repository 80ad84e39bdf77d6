// `--set key=value`: JSON when the value parses as JSON, a plain string otherwise.

#include "parameter_overrides.hpp"

#include <charconv>

#include "texgen/core/error.hpp"

namespace texgen::cli {

namespace {

// nlohmann::json stores any bytes as a string but cannot write one that is not UTF-8 (it
// throws type_error), and every message that quotes a refused value writes it: such an
// assignment is refused here, where it enters.
bool is_utf8(const std::string& text) {
  try {
    (void)nlohmann::json(text).dump();
    return true;
  } catch (const nlohmann::json::type_error&) {
    return false;
  }
}

}  // namespace

nlohmann::json parse_assignments(const std::vector<std::string>& assignments) {
  nlohmann::json result = nlohmann::json::object();
  for (const std::string& assignment : assignments) {
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == assignment.size()) {
      throw core::Error("--set " + assignment,
                        "expected key=value with a non-empty key and value, e.g. --set "
                        "octaves=6; texgen solid --list shows the keys");
    }
    if (!is_utf8(assignment)) {
      throw core::Error("--set " + assignment, "is not UTF-8 text");
    }
    const std::string key = assignment.substr(0, equals);
    const std::string text = assignment.substr(equals + 1);
    nlohmann::json value = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    result[key] = value.is_discarded() ? nlohmann::json(text) : std::move(value);
  }
  return result;
}

std::uint64_t parse_seed(const std::string& text, std::uint64_t fallback) {
  if (text.empty()) return fallback;
  std::uint64_t seed = 0;
  const char* const end = text.data() + text.size();
  const auto [next, error] = std::from_chars(text.data(), end, seed);
  if (error != std::errc() || next != end) {
    throw core::Error("--seed " + text, "must be a whole number from 0 to 2^64-1");
  }
  return seed;
}

nlohmann::json apply_overrides(nlohmann::json base, const nlohmann::json& overrides) {
  if (!base.is_object()) {
    base = nlohmann::json::object();
  }
  for (const auto& [key, value] : overrides.items()) {
    base[key] = value;
  }
  return base;
}

}  // namespace texgen::cli
