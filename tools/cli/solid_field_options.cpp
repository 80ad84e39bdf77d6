#include "solid_field_options.hpp"

#include <charconv>
#include <chrono>
#include <system_error>

#include "parameter_overrides.hpp"
#include "pattern_help.hpp"
#include "texgen/core/error.hpp"

namespace texgen::cli {

namespace {

/// The pattern from the command line and/or the preset; they must agree when both are given.
std::string resolve_pattern(const SolidFieldRequest& request,
                            const std::optional<procedural::SolidPreset>& preset,
                            const std::string& command) {
  if (preset && !request.pattern.empty() && preset->pattern != request.pattern) {
    throw core::Error("--preset " + request.preset, "is for pattern '" + preset->pattern +
                                                        "' but the command asks for '" +
                                                        request.pattern + "'; drop one of them");
  }
  if (!request.pattern.empty()) {
    return request.pattern;
  }
  if (preset) {
    return preset->pattern;
  }
  throw core::Error(command, "no pattern given; name one of " + pattern_names() +
                                 " (or give --preset); see texgen solid --list");
}

/// --seed S, or the preset's seed, or 0.
std::uint64_t resolve_seed(const SolidFieldRequest& request,
                           const std::optional<procedural::SolidPreset>& preset) {
  return parse_seed(request.seed, preset ? preset->seed.value_or(0) : 0);
}

}  // namespace

void add_solid_field_options(CLI::App& command, SolidFieldRequest& request) {
  command.add_option("--seed", request.seed, "Noise seed, 0..2^64-1 (default: preset or 0)")
      ->type_name("S");
  command
      .add_option("--preset", request.preset,
                  "Preset: a JSON file {\"pattern\", \"seed\", \"parameters\"} or a shipped "
                  "preset name (see texgen solid --list)")
      ->type_name("FILE|NAME");
  command
      .add_option("--set", request.assignments,
                  "Override a parameter, key=value (value as JSON, else as text); repeatable")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

SolidFieldChoice resolve_solid_field(const SolidFieldRequest& request, double tile_period,
                                     const std::string& command) {
  SolidFieldChoice choice;
  if (!request.preset.empty()) {
    choice.preset = procedural::load_solid_preset(request.preset);
  }
  choice.pattern = resolve_pattern(request, choice.preset, command);
  procedural::SolidOptions options;
  options.seed = resolve_seed(request, choice.preset);
  options.tile_period = tile_period;
  choice.seed = options.seed;
  choice.parameters =
      apply_overrides(choice.preset ? choice.preset->parameters : nlohmann::json::object(),
                      parse_assignments(request.assignments));
  const auto start = std::chrono::steady_clock::now();
  choice.field = procedural::make_solid(choice.pattern, choice.parameters, options);
  choice.setup_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return choice;
}

}  // namespace texgen::cli
