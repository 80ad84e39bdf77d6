// ColorRamp <-> JSON: stops {"t": 0..1, "color": "#rrggbb" | [r, g, b]} in sRGB.

#include <cctype>
#include <string>

#include "texgen/core/error.hpp"
#include "texgen/procedural/color_ramp.hpp"

namespace texgen::procedural {
namespace {

const char* const kStopForm = "expected {\"t\": 0..1, \"color\": \"#rrggbb\" or [r, g, b] in 0..1}";

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  const int lower = std::tolower(static_cast<unsigned char>(c));
  if (lower >= 'a' && lower <= 'f') return lower - 'a' + 10;
  return -1;
}

glm::vec3 parse_hex_color(const std::string& text, const std::string& where) {
  const auto bad = [&] {
    return core::Error(where, "colour \"" + text + "\" is not of the form #rrggbb (hex digits)");
  };
  if (text.size() != 7 || text[0] != '#') throw bad();
  glm::vec3 color{0.0f};
  for (int c = 0; c < 3; ++c) {
    const int hi = hex_digit(text[static_cast<std::size_t>(1 + 2 * c)]);
    const int lo = hex_digit(text[static_cast<std::size_t>(2 + 2 * c)]);
    if (hi < 0 || lo < 0) throw bad();
    color[c] = static_cast<float>(hi * 16 + lo) / 255.0f;
  }
  return color;
}

glm::vec3 parse_color(const nlohmann::json& value, const std::string& where) {
  if (value.is_string()) return parse_hex_color(value.get<std::string>(), where);
  if (value.is_array() && value.size() == 3) {
    glm::vec3 color{0.0f};
    for (int c = 0; c < 3; ++c) {
      const nlohmann::json& component = value[static_cast<std::size_t>(c)];
      if (!component.is_number()) {
        throw core::Error(where, "colour component " + component.dump() +
                                     " is not a number (sRGB components are 0..1)");
      }
      color[c] = component.get<float>();
    }
    return color;  // range checked by the ColorRamp constructor
  }
  throw core::Error(where, "colour " + value.dump() + " is neither \"#rrggbb\" nor [r, g, b]");
}

}  // namespace

ColorRamp ColorRamp::from_json(const nlohmann::json& stops, const std::string& context) {
  if (!stops.is_array()) {
    throw core::Error(context, "expected an array of colour stops, got " + stops.dump());
  }
  std::vector<ColorStop> parsed;
  parsed.reserve(stops.size());
  for (std::size_t i = 0; i < stops.size(); ++i) {
    const nlohmann::json& stop = stops[i];
    const std::string where = context + " stop " + std::to_string(i);
    if (!stop.is_object())
      throw core::Error(where, std::string(kStopForm) + ", got " + stop.dump());
    for (auto it = stop.begin(); it != stop.end(); ++it) {
      if (it.key() != "t" && it.key() != "color") {
        throw core::Error(where, "unknown key \"" + it.key() + "\"; " + kStopForm);
      }
    }
    if (!stop.contains("t") || !stop.contains("color")) {
      throw core::Error(where, std::string("missing \"t\" or \"color\"; ") + kStopForm);
    }
    if (!stop["t"].is_number()) {
      throw core::Error(where, "t = " + stop["t"].dump() + " is not a number in [0, 1]");
    }
    ColorStop parsed_stop;
    parsed_stop.t = stop["t"].get<float>();
    parsed_stop.srgb = parse_color(stop["color"], where);
    parsed.push_back(parsed_stop);
  }
  return ColorRamp(std::move(parsed), context);
}

nlohmann::json ColorRamp::to_json() const {
  nlohmann::json stops = nlohmann::json::array();
  for (const ColorStop& stop : stops_) {
    stops.push_back({{"t", stop.t}, {"color", {stop.srgb.r, stop.srgb.g, stop.srgb.b}}});
  }
  return stops;
}

}  // namespace texgen::procedural
