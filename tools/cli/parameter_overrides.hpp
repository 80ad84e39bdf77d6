#pragma once
/// \file
/// `--set key=value` assignments: parsing and applying them over a parameter object.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace texgen::cli {

/// Parses `key=value` strings into a JSON object. The value is read as JSON when it parses
/// (`3`, `0.5`, `true`, `[1,2,3]`, `"text"`), else taken as a plain string (`mode=ridged`).
/// A later assignment of the same key wins. Throws core::Error for a missing '=', an empty
/// key or an empty value, and for an assignment that is not UTF-8 text.
nlohmann::json parse_assignments(const std::vector<std::string>& assignments);

/// `--seed` text as a seed: a whole number 0..2^64-1, or `fallback` when `text` is empty.
/// Throws core::Error for anything else.
std::uint64_t parse_seed(const std::string& text, std::uint64_t fallback);

/// `base` (a JSON object) with every key of `overrides` replaced or added.
nlohmann::json apply_overrides(nlohmann::json base, const nlohmann::json& overrides);

}  // namespace texgen::cli
