#include "texgen/synthesis/plane/settings.hpp"

#include <functional>
#include <limits>
#include <vector>

#include "texgen/core/error.hpp"

namespace texgen::synthesis {
namespace {

struct Setting {
  const char* name;
  const char* help;
  std::function<void(SynthesisSettings&, double)> set;
  std::function<double(const SynthesisSettings&)> get;
  bool integer;
};

const std::vector<Setting>& all_settings() {
  static const std::vector<Setting> settings = {
      {"neighbourhood", "neighbourhood edge in texels, odd, 3..15",
       [](SynthesisSettings& s, double v) { s.plane.neighbourhood = static_cast<int>(v); },
       [](const SynthesisSettings& s) { return static_cast<double>(s.plane.neighbourhood); }, true},
      {"levels", "stack levels, 0 = as many as the exemplar holds, 0..8",
       [](SynthesisSettings& s, double v) { s.plane.levels = static_cast<int>(v); },
       [](const SynthesisSettings& s) { return static_cast<double>(s.plane.levels); }, true},
      {"iterations", "search + vote passes per level (the coarsest gets twice), 1..32",
       [](SynthesisSettings& s, double v) { s.plane.iterations = static_cast<int>(v); },
       [](const SynthesisSettings& s) { return static_cast<double>(s.plane.iterations); }, true},
      {"jitter", "largest jitter offset at each upsampling, in texels, 0..8",
       [](SynthesisSettings& s, double v) { s.plane.jitter = static_cast<int>(v); },
       [](const SynthesisSettings& s) { return static_cast<double>(s.plane.jitter); }, true},
      {"jitter_block", "edge of a jittered block, in texels, 1..64",
       [](SynthesisSettings& s, double v) { s.plane.jitter_block = static_cast<int>(v); },
       [](const SynthesisSettings& s) { return static_cast<double>(s.plane.jitter_block); }, true},
      {"occurrence_weight", "occurrence penalty weight (over-used neighbourhoods cost more), 0..10",
       [](SynthesisSettings& s, double v) { s.plane.occurrence_weight = v; },
       [](const SynthesisSettings& s) { return s.plane.occurrence_weight; }, false},
      {"max_copy_area", "verbatim regions past this many positions cost more, 0 = no limit",
       [](SynthesisSettings& s, double v) { s.plane.max_copy_area = v; },
       [](const SynthesisSettings& s) { return s.plane.max_copy_area; }, false},
      {"copy_weight", "scale of that cost, in neighbourhood spreads, 0..100",
       [](SynthesisSettings& s, double v) { s.plane.copy_weight = v; },
       [](const SynthesisSettings& s) { return s.plane.copy_weight; }, false},
      {"relief", "height amplitude in texels (height 0..1 spans +-relief texels), > 0",
       [](SynthesisSettings& s, double v) {
         if (!(v > 0.0 && v <= 1e4)) {
           throw core::Error("--set relief", "give a number in (0, 10000] texels");
         }
         s.relief = v;
       },
       [](const SynthesisSettings& s) { return s.relief; }, false},
  };
  return settings;
}

std::string known_keys() {
  std::string keys;
  for (const Setting& s : all_settings()) keys += (keys.empty() ? "" : ", ") + std::string(s.name);
  return keys;
}

}  // namespace

SynthesisSettings apply_settings(SynthesisSettings settings, const nlohmann::json& values) {
  for (const auto& [key, value] : values.items()) {
    const Setting* found = nullptr;
    for (const Setting& s : all_settings())
      if (key == s.name) found = &s;
    if (found == nullptr) {
      throw core::Error("--set " + key, "unknown synthesis setting; known: " + known_keys());
    }
    if (!value.is_number() || (found->integer && !value.is_number_integer())) {
      throw core::Error("--set " + key + "=" + value.dump(),
                        found->integer ? "give a whole number" : "give a number");
    }
    const double number = value.get<double>();
    // An integer setting is cast to int: a whole number beyond an int's range is refused
    // before the cast (its own range is checked where the setting is used).
    if (found->integer &&
        !(number >= std::numeric_limits<int>::min() && number <= std::numeric_limits<int>::max())) {
      throw core::Error("--set " + key + "=" + value.dump(), "is out of range");
    }
    found->set(settings, number);
  }
  return settings;
}

nlohmann::json settings_json(const SynthesisSettings& settings) {
  nlohmann::json out = nlohmann::json::object();
  for (const Setting& s : all_settings()) {
    if (s.integer) {
      out[s.name] = static_cast<int>(s.get(settings));
    } else {
      out[s.name] = s.get(settings);
    }
  }
  return out;
}

std::string describe_settings() {
  const SynthesisSettings defaults;
  const nlohmann::json values = settings_json(defaults);
  std::string text;
  for (const Setting& s : all_settings()) {
    text +=
        "  " + std::string(s.name) + " (default " + values[s.name].dump() + "): " + s.help + "\n";
  }
  return text;
}

}  // namespace texgen::synthesis
