// ParameterInfo builders and the ParameterReader that validates a pattern's JSON parameters.

#include "texgen/procedural/parameters.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "solid_format.h"
#include "texgen/core/error.hpp"

namespace texgen::procedural {
namespace {

enum class Kind { number, choice, vector, ramp };

Kind kind_of(const ParameterInfo& info) {
  const nlohmann::json& d = info.default_value;
  if (d.is_number()) return Kind::number;
  if (d.is_string()) return Kind::choice;
  if (d.is_array() && !d.empty() && d.front().is_number()) return Kind::vector;
  return Kind::ramp;
}

std::string range_text(const ParameterInfo& info) {
  return "[" + solid_impl::format_number(info.min) + ", " + solid_impl::format_number(info.max) +
         "]";
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

/// Equal, or numbers (or arrays of them) within a relative 1e-12: recomputing an effective
/// value from a previous effective value must not count as a new adjustment.
bool nearly_equal(const nlohmann::json& a, const nlohmann::json& b) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>();
    const double y = b.get<double>();
    return std::abs(x - y) <= 1e-12 * std::max(std::abs(x), std::abs(y));
  }
  if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!nearly_equal(a[i], b[i])) return false;
    }
    return true;
  }
  return a == b;
}

bool is_real(const nlohmann::json& value) {
  return value.is_number() && std::isfinite(value.get<double>());
}

}  // namespace

ParameterInfo number_parameter(std::string name, std::string unit, std::string description,
                               double default_value, double min, double max) {
  return {std::move(name), std::move(unit), std::move(description), default_value, min, max};
}

ParameterInfo choice_parameter(std::string name, std::string description, std::string default_value,
                               std::vector<std::string> choices) {
  description += " (" + joined(choices) + ")";
  return {std::move(name),   "", std::move(description), std::move(default_value), 0.0, 0.0,
          std::move(choices)};
}

ParameterInfo vector_parameter(std::string name, std::string unit, std::string description,
                               glm::dvec3 default_value, double min, double max) {
  return {std::move(name),
          std::move(unit),
          std::move(description),
          nlohmann::json::array({default_value.x, default_value.y, default_value.z}),
          min,
          max};
}

ParameterInfo ramp_parameter(std::string name, std::string description,
                             nlohmann::json default_stops) {
  return {std::move(name),
          "sRGB colour stops",
          std::move(description),
          std::move(default_stops),
          0.0,
          0.0};
}

ParameterReader::ParameterReader(const PatternInfo& pattern, const nlohmann::json& given,
                                 std::string kind)
    : pattern_(&pattern), kind_(std::move(kind)) {
  if (!given.is_null() && !given.is_object()) {
    throw core::Error(generator() + " parameters",
                      "expected a JSON object {\"name\": value, ...}, got " + given.dump());
  }
  if (given.is_object()) {
    for (auto it = given.begin(); it != given.end(); ++it) {
      bool known = false;
      for (const ParameterInfo& info : pattern.parameters) known = known || info.name == it.key();
      if (!known) {
        std::vector<std::string> names;
        for (const ParameterInfo& info : pattern.parameters) names.push_back(info.name);
        throw core::Error(subject(it.key()), "unknown parameter; valid keys: " + joined(names));
      }
    }
  }
  for (const ParameterInfo& info : pattern.parameters) {
    const bool present = given.is_object() && given.contains(info.name);
    const nlohmann::json& value = present ? given[info.name] : info.default_value;
    check(info, value);
    values_[info.name] = value;
  }
}

void ParameterReader::check(const ParameterInfo& info, const nlohmann::json& value) const {
  switch (kind_of(info)) {
    case Kind::number:
      if (!is_real(value)) {
        throw core::Error(
            subject(info.name),
            value.dump() + " is not a number; expected a number in " + range_text(info));
      }
      if (value.get<double>() < info.min || value.get<double>() > info.max) {
        throw core::Error(subject(info.name),
                          value.dump() + " is out of range; expected " + range_text(info));
      }
      return;
    case Kind::choice:
      if (!value.is_string()) {
        throw core::Error(subject(info.name), value.dump() + " is not a string; expected one of " +
                                                  joined(info.choices));
      }
      for (const std::string& choice : info.choices) {
        if (choice == value.get<std::string>()) return;
      }
      throw core::Error(
          subject(info.name),
          value.dump() + " is not a valid choice; expected one of " + joined(info.choices));
    case Kind::vector:
      if (!value.is_array() || value.size() != 3) {
        throw core::Error(subject(info.name),
                          value.dump() + " is not a vector; expected [x, y, z]");
      }
      for (const nlohmann::json& component : value) {
        if (!is_real(component)) {
          throw core::Error(subject(info.name),
                            value.dump() + " has a component that is not a number");
        }
        if (component.get<double>() < info.min || component.get<double>() > info.max) {
          throw core::Error(subject(info.name), value.dump() +
                                                    " has a component out of range; expected " +
                                                    "each in " + range_text(info));
        }
      }
      return;
    case Kind::ramp:
      ColorRamp::from_json(value, subject(info.name));  // throws with the stop at fault
      return;
  }
}

const ParameterInfo& ParameterReader::declared(const std::string& name) const {
  for (const ParameterInfo& info : pattern_->parameters) {
    if (info.name == name) return info;
  }
  throw std::logic_error(generator() + " reads undeclared parameter " + name);
}

double ParameterReader::number(const std::string& name) const {
  declared(name);
  return values_.at(name).get<double>();
}

std::string ParameterReader::choice(const std::string& name) const {
  declared(name);
  return values_.at(name).get<std::string>();
}

glm::dvec3 ParameterReader::vector(const std::string& name) const {
  declared(name);
  const nlohmann::json& v = values_.at(name);
  return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}

ColorRamp ParameterReader::ramp(const std::string& name) const {
  declared(name);
  return ColorRamp::from_json(values_.at(name), subject(name));
}

void ParameterReader::adjust(const std::string& name, const nlohmann::json& effective) {
  declared(name);
  if (nearly_equal(values_.at(name), effective)) return;
  if (!adjustments_.contains(name)) adjustments_[name]["requested"] = values_.at(name);
  adjustments_[name]["effective"] = effective;
  values_[name] = effective;
}

std::string ParameterReader::subject(const std::string& name) const {
  return generator() + " parameter \"" + name + "\"";
}

}  // namespace texgen::procedural
