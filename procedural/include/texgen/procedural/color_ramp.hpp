#pragma once
/// \file
/// Colour ramps as data: a sorted list of colour stops, given in sRGB (as in presets and
/// colour pickers), stored and interpolated in linear RGB (as the renderer shades).
///
/// JSON form: an array of stops `{"t": 0..1, "color": "#rrggbb" | [r, g, b]}` where the
/// array components are sRGB values in [0, 1]. The order of stops in the array does not
/// matter; stops with equal `t` make a hard edge (the later one in the array wins at `t`).

#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

namespace texgen::procedural {

/// sRGB-encoded component in [0, 1] → linear component in [0, 1] (IEC 61966-2-1).
float srgb_to_linear(float encoded);
/// Linear component in [0, 1] → sRGB-encoded component in [0, 1].
float linear_to_srgb(float linear);

/// One stop of a ramp.
struct ColorStop {
  float t = 0.0f;          ///< position along the ramp, in [0, 1]
  glm::vec3 srgb{0.0f};    ///< the colour as given, sRGB-encoded, each in [0, 1]
  glm::vec3 linear{0.0f};  ///< the same colour in linear RGB (filled by ColorRamp)
};

/// A piecewise-linear colour function of t in [0, 1], interpolated in linear RGB.
/// Immutable, cheap to copy, thread-safe.
class ColorRamp {
 public:
  /// Validates and sorts `stops` (stable: equal `t` keep their order). Only `t` and
  /// `srgb` are read; `linear` is computed. Throws core::Error naming `context` when
  /// there is no stop, a `t` is outside [0, 1] or a component outside [0, 1] (or NaN).
  explicit ColorRamp(std::vector<ColorStop> stops, const std::string& context = "colour ramp");

  /// Parses the JSON form (see the file comment). Throws core::Error naming `context` and
  /// the offending stop, saying what is wrong and what is expected.
  static ColorRamp from_json(const nlohmann::json& stops,
                             const std::string& context = "colour ramp");

  /// The JSON form, colours as sRGB arrays [r, g, b] (the values given).
  nlohmann::json to_json() const;

  /// Linear RGB at `t`, clamped to [0, 1] first (NaN counts as 0). Before the first stop
  /// the first colour holds, after the last stop the last colour.
  glm::vec3 evaluate(float t) const;

  /// The stops, sorted by t, with their linear colours.
  const std::vector<ColorStop>& stops() const noexcept { return stops_; }

 private:
  std::vector<ColorStop> stops_;
};

}  // namespace texgen::procedural
