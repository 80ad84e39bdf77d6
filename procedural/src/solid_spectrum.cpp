// The spectrum cases (patterns and presets) and their measurement on a baked tile.

#include "texgen/procedural/solid_spectrum.hpp"

#include <algorithm>
#include <optional>

#include "texgen/core/progress.hpp"
#include "texgen/core/tile_domain.hpp"
#include "texgen/procedural/solid.hpp"

namespace texgen::procedural {
namespace {

/// The twin of a marble or wood case without its designed periodic term.
std::optional<SpectrumCase> aperiodic_twin(const SpectrumCase& c) {
  const char* key = c.pattern == "marble" ? "vein_frequency"
                    : c.pattern == "wood" ? "ring_frequency"
                                          : nullptr;
  if (!key) return std::nullopt;
  SpectrumCase twin = c;
  twin.name += c.pattern == "marble" ? " (no veins)" : " (no rings)";
  twin.parameters[key] = 0.001;
  twin.periodic_by_design = false;
  return twin;
}

void add_case(std::vector<SpectrumCase>& cases, SpectrumCase c) {
  c.periodic_by_design = c.pattern == "marble" || c.pattern == "wood";
  const auto twin = aperiodic_twin(c);
  cases.push_back(std::move(c));
  if (twin) cases.push_back(*twin);
}

}  // namespace

std::vector<SpectrumCase> spectrum_cases() {
  std::vector<SpectrumCase> cases;
  for (const PatternInfo& pattern : solid_patterns()) {
    add_case(cases, {pattern.name, pattern.name, nlohmann::json::object(), 0, false});
  }
  for (const std::string& name : solid_preset_names()) {
    const SolidPreset preset = load_solid_preset(name);
    add_case(cases, {name, preset.pattern, preset.parameters, preset.seed.value_or(0), false});
  }
  return cases;
}

SolidSpectrum measure_solid_spectrum(const core::Field& field, int size, int threads,
                                     const SpectrumOptions& options) {
  core::TileDomain domain;
  domain.size = size;
  const core::TextureSet set = core::bake_tile(field, domain, threads, core::Progress::silent());
  const auto texels = static_cast<std::size_t>(size) * static_cast<std::size_t>(size);
  const auto* height = static_cast<const float*>(set.height.localpixels());
  const auto* color = static_cast<const float*>(set.basecolor.localpixels());
  const float amplitude = set.height_amplitude;
  std::vector<float> encoded(texels), lum(texels);
  for (std::size_t i = 0; i < texels; ++i) {
    const float h = amplitude > 0.0f ? 0.5f + height[i] / (2.0f * amplitude) : 0.5f;
    encoded[i] = std::clamp(h, 0.0f, 1.0f);
    lum[i] = luminance({color[3 * i], color[3 * i + 1], color[3 * i + 2]});
  }
  const auto n = static_cast<std::size_t>(size);
  return {measure_spectrum(encoded, n, options), measure_spectrum(lum, n, options)};
}

SolidSpectrum measure_solid_spectrum(const SpectrumCase& spectrum_case, int size, int threads,
                                     const SpectrumOptions& options) {
  SolidOptions solid;
  solid.seed = spectrum_case.seed;
  const auto field = make_solid(spectrum_case.pattern, spectrum_case.parameters, solid);
  return measure_solid_spectrum(*field, size, threads, options);
}

}  // namespace texgen::procedural
