#pragma once
// Shared by the preset and `--set` harnesses: builds what a parameter object configures,
// the way the CLI does, so every value the readers accept is also used once.

#include <array>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "texgen/core/field.hpp"
#include "texgen/procedural/solid.hpp"
#include "texgen/surfaces/reaction_diffusion/system.hpp"

namespace texgen::fuzz {

/// True when `name` is a reaction-diffusion system.
inline bool is_rd_system(const std::string& name) {
  for (const auto& system : surfaces::rd::systems()) {
    if (system.name == name) return true;
  }
  return false;
}

/// make_system for a reaction-diffusion name, else make_solid (tileable when `tileable`),
/// whose field is then evaluated at a few points; core::Error is the accepted refusal.
inline void build_generator(const std::string& name, const nlohmann::json& parameters,
                            std::uint64_t seed, bool tileable) {
  expect_success_or_error([&] {
    if (is_rd_system(name)) {
      (void)surfaces::rd::make_system(name, parameters, seed);
      return;
    }
    procedural::SolidOptions options;
    options.seed = seed;
    options.tile_period = tileable ? 1.0 : 0.0;
    const auto field = procedural::make_solid(name, parameters, options);
    std::array<core::SurfaceSample, 3> samples{};
    samples[1].position = {0.25, -0.5, 3.0};
    samples[2].position = {1e6, 1e-6, -7.5};
    samples[2].footprint = 0.01f;
    std::array<core::FieldSample, 3> out{};
    field->evaluate(samples, out);
  });
}

}  // namespace texgen::fuzz
