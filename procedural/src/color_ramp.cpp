// ColorRamp: validation, sorting and linear-RGB interpolation; the sRGB transfer functions.

#include "texgen/procedural/color_ramp.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "solid_format.h"
#include "texgen/core/error.hpp"

namespace texgen::procedural {

float srgb_to_linear(float encoded) {
  const double c = static_cast<double>(encoded);
  const double linear = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  return static_cast<float>(linear);
}

float linear_to_srgb(float linear) {
  const double c = static_cast<double>(linear);
  const double encoded = c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  return static_cast<float>(encoded);
}

namespace {

bool in_unit_interval(float v) {
  return v >= 0.0f && v <= 1.0f;
}  // false for NaN

std::string stop_label(std::size_t index) {
  return "stop " + std::to_string(index);
}

}  // namespace

ColorRamp::ColorRamp(std::vector<ColorStop> stops, const std::string& context)
    : stops_(std::move(stops)) {
  if (stops_.empty()) {
    throw core::Error(context, "no colour stops; give at least one {\"t\": 0..1, \"color\": ...}");
  }
  for (std::size_t i = 0; i < stops_.size(); ++i) {
    ColorStop& stop = stops_[i];
    if (!in_unit_interval(stop.t)) {
      throw core::Error(
          context + " " + stop_label(i),
          "t = " + solid_impl::format_number(static_cast<double>(stop.t)) + " is outside [0, 1]");
    }
    for (int c = 0; c < 3; ++c) {
      if (!in_unit_interval(stop.srgb[c])) {
        throw core::Error(context + " " + stop_label(i),
                          "colour component " +
                              solid_impl::format_number(static_cast<double>(stop.srgb[c])) +
                              " is outside [0, 1] (sRGB components are 0..1)");
      }
      stop.linear[c] = srgb_to_linear(stop.srgb[c]);
    }
  }
  std::stable_sort(stops_.begin(), stops_.end(),
                   [](const ColorStop& a, const ColorStop& b) { return a.t < b.t; });
}

glm::vec3 ColorRamp::evaluate(float t) const {
  const float u = t >= 0.0f ? std::min(t, 1.0f) : 0.0f;  // NaN fails t >= 0
  // First stop strictly after u: the segment [before, after) contains u.
  const auto after = std::upper_bound(stops_.begin(), stops_.end(), u,
                                      [](float value, const ColorStop& s) { return value < s.t; });
  if (after == stops_.begin()) return stops_.front().linear;
  if (after == stops_.end()) return stops_.back().linear;
  const ColorStop& a = *(after - 1);
  const ColorStop& b = *after;
  const float w = (u - a.t) / (b.t - a.t);  // b.t > u >= a.t, so no division by zero
  return a.linear + (b.linear - a.linear) * w;
}

}  // namespace texgen::procedural
