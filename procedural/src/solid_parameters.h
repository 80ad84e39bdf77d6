#pragma once
// Declaring pattern parameters (ParameterInfo builders) and reading a user's JSON object
// against those declarations: unknown keys, wrong types and out-of-range values are
// reported as core::Error; every parameter gets its value or its default.

#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "texgen/procedural/color_ramp.hpp"
#include "texgen/procedural/solid.hpp"

namespace texgen::procedural::solid_impl {

/// A floating-point parameter with an inclusive range.
ParameterInfo number_parameter(std::string name, std::string unit, std::string description,
                               double default_value, double min, double max);

/// A string parameter that must be one of `choices`.
ParameterInfo choice_parameter(std::string name, std::string description, std::string default_value,
                               std::vector<std::string> choices);

/// A 3-vector parameter, [x, y, z], each component in [min, max].
ParameterInfo vector_parameter(std::string name, std::string unit, std::string description,
                               glm::dvec3 default_value, double min, double max);

/// A colour ramp parameter (JSON array of stops, see color_ramp.hpp).
ParameterInfo ramp_parameter(std::string name, std::string description,
                             nlohmann::json default_stops);

/// The validated parameters of one pattern instance.
class ParameterReader {
 public:
  /// Validates `given` (a JSON object, or null for "all defaults") against `pattern`.
  /// Throws core::Error for a non-object, an unknown key (listing the valid keys), a value
  /// of the wrong type, out of range (stating the range) or not among the choices.
  ParameterReader(const PatternInfo& pattern, const nlohmann::json& given);

  double number(const std::string& name) const;
  std::string choice(const std::string& name) const;
  glm::dvec3 vector(const std::string& name) const;
  ColorRamp ramp(const std::string& name) const;

  /// Records that `name` is used with `effective` instead of the requested value (e.g.
  /// rounded for tiling); no-op when they are equal.
  void adjust(const std::string& name, const nlohmann::json& effective);

  /// "solid:<pattern> parameter "<name>"": the subject of an error about `name`.
  std::string subject(const std::string& name) const;
  /// "solid:<pattern>".
  std::string generator() const { return "solid:" + pattern_->name; }

  /// Every parameter's effective value, by name.
  const nlohmann::json& values() const noexcept { return values_; }
  /// {name: {"requested": ..., "effective": ...}} for every adjusted parameter.
  const nlohmann::json& adjustments() const noexcept { return adjustments_; }

 private:
  const ParameterInfo& declared(const std::string& name) const;
  void check(const ParameterInfo& info, const nlohmann::json& value) const;

  const PatternInfo* pattern_;
  nlohmann::json values_ = nlohmann::json::object();
  nlohmann::json adjustments_ = nlohmann::json::object();
};

}  // namespace texgen::procedural::solid_impl
