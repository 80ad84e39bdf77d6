#pragma once
/// \file
/// Declared generator parameters (name, unit, range, default) and reading a user's JSON
/// object against those declarations: unknown keys, wrong types and out-of-range values are
/// reported as core::Error; every parameter gets its value or its default. Solid textures
/// and reaction-diffusion systems declare their parameters this way.

#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "texgen/procedural/color_ramp.hpp"

namespace texgen::procedural {

/// Documentation of one pattern parameter: shown by `--help`, checked by make_solid.
struct ParameterInfo {
  std::string name;         ///< key in presets and `--set k=v`
  std::string unit;         ///< e.g. "object units", "cycles/unit", "" for unitless
  std::string description;  ///< one line
  /// Its JSON type is the parameter's type: a number (a float; integers are accepted), a
  /// string (one of `choices`), an array of 3 numbers (a vector; min/max bound each
  /// component), or an array of colour stops (a ramp, see color_ramp.hpp).
  nlohmann::json default_value;
  double min = 0.0;  ///< inclusive range for numbers (ignored for strings / ramps)
  double max = 0.0;
  /// Allowed values of a string parameter (empty for other kinds).
  std::vector<std::string> choices = {};
};

/// A solid pattern and its parameters.
struct PatternInfo {
  std::string name;         ///< "marble", "granite", ...
  std::string description;  ///< one line
  std::vector<ParameterInfo> parameters;
};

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
  /// `kind` prefixes the generator name: "solid" gives "solid:<pattern>".
  ParameterReader(const PatternInfo& pattern, const nlohmann::json& given,
                  std::string kind = "solid");

  double number(const std::string& name) const;
  std::string choice(const std::string& name) const;
  glm::dvec3 vector(const std::string& name) const;
  ColorRamp ramp(const std::string& name) const;

  /// Records that `name` is used with `effective` instead of the requested value (e.g.
  /// rounded for tiling); no-op when they are equal.
  void adjust(const std::string& name, const nlohmann::json& effective);

  /// "<kind>:<pattern> parameter "<name>"": the subject of an error about `name`.
  std::string subject(const std::string& name) const;
  /// "<kind>:<pattern>", e.g. "solid:marble".
  std::string generator() const { return kind_ + ":" + pattern_->name; }

  /// Every parameter's effective value, by name.
  const nlohmann::json& values() const noexcept { return values_; }
  /// {name: {"requested": ..., "effective": ...}} for every adjusted parameter.
  const nlohmann::json& adjustments() const noexcept { return adjustments_; }

 private:
  const ParameterInfo& declared(const std::string& name) const;
  void check(const ParameterInfo& info, const nlohmann::json& value) const;

  const PatternInfo* pattern_;
  std::string kind_;
  nlohmann::json values_ = nlohmann::json::object();
  nlohmann::json adjustments_ = nlohmann::json::object();
};

}  // namespace texgen::procedural
