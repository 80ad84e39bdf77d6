// Pattern and parameter documentation for `texgen solid --list` and `--help`.

#include "pattern_help.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace texgen::cli {

namespace {

std::string number_text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

std::string range_text(const procedural::ParameterInfo& parameter) {
  std::string text = "[" + number_text(parameter.min) + ", " + number_text(parameter.max) + "]";
  if (!parameter.unit.empty()) {
    text += " " + parameter.unit;
  }
  return text;
}

bool is_vector(const nlohmann::json& value) {
  return value.is_array() && !value.empty() &&
         std::all_of(value.begin(), value.end(), [](const auto& v) { return v.is_number(); });
}

/// "number in [0, 100] cycles/unit", "one of a|b", "3-vector, each in [...]", "colour ramp".
std::string kind_text(const procedural::ParameterInfo& parameter) {
  const nlohmann::json& value = parameter.default_value;
  if (value.is_number()) {
    return "number in " + range_text(parameter);
  }
  if (value.is_string()) {
    if (parameter.choices.empty()) {
      return "text";
    }
    std::string choices;
    for (const std::string& choice : parameter.choices) {
      choices += (choices.empty() ? "" : "|") + choice;
    }
    return "one of " + choices;
  }
  if (is_vector(value)) {
    return std::to_string(value.size()) + "-vector, each in " + range_text(parameter);
  }
  if (value.is_array()) {
    return "colour ramp: [{\"t\": 0..1, \"color\": \"#rrggbb\"}, ...]";
  }
  return value.type_name();
}

}  // namespace

const procedural::PatternInfo* find_pattern(const std::string& name) {
  for (const procedural::PatternInfo& pattern : procedural::solid_patterns()) {
    if (pattern.name == name) {
      return &pattern;
    }
  }
  return nullptr;
}

std::string pattern_names() {
  return catalog_names(procedural::solid_patterns());
}

std::string pattern_summary() {
  return catalog_summary(procedural::solid_patterns());
}

std::string catalog_names(const std::vector<procedural::PatternInfo>& catalog) {
  std::string names;
  for (const procedural::PatternInfo& pattern : catalog) {
    names += (names.empty() ? "" : ", ") + pattern.name;
  }
  return names;
}

std::string catalog_summary(const std::vector<procedural::PatternInfo>& catalog) {
  std::size_t width = 0;
  for (const procedural::PatternInfo& pattern : catalog) {
    width = std::max(width, pattern.name.size());
  }
  std::ostringstream text;
  for (const procedural::PatternInfo& pattern : catalog) {
    text << "  " << pattern.name << std::string(width + 2 - pattern.name.size(), ' ')
         << pattern.description << "\n";
  }
  return text.str();
}

std::string pattern_details(const procedural::PatternInfo& pattern) {
  std::ostringstream text;
  text << pattern.name << ": " << pattern.description << "\n";
  for (const procedural::ParameterInfo& parameter : pattern.parameters) {
    text << "  " << parameter.name << "  (" << kind_text(parameter) << "; default "
         << parameter.default_value.dump() << ")\n"
         << "      " << parameter.description << "\n";
  }
  return text.str();
}

std::string all_pattern_details() {
  return catalog_details(procedural::solid_patterns(), procedural::solid_preset_names());
}

std::string catalog_details(const std::vector<procedural::PatternInfo>& catalog,
                            const std::vector<std::string>& presets) {
  std::ostringstream text;
  for (const procedural::PatternInfo& pattern : catalog) {
    text << pattern_details(pattern) << "\n";
  }
  if (!presets.empty()) {
    text << "Shipped presets (--preset NAME):";
    for (const std::string& preset : presets) {
      text << " " << preset;
    }
    text << "\n";
  }
  return text.str();
}

}  // namespace texgen::cli
