// Shared fractal / warp parameters of the solid patterns and their NoiseSpec.

#include "solid_noise_params.h"

#include <stdexcept>

#include "solid_tiling.h"
#include "texgen/core/error.hpp"

namespace texgen::procedural::solid_impl {

void add_fractal_parameters(std::vector<ParameterInfo>& parameters, const std::string& prefix,
                            const std::string& what, const FractalDefaults& defaults) {
  parameters.push_back(number_parameter(
      prefix + "frequency", "cycles/unit",
      "first-octave frequency of the " + what + " (tileable: whole cycles per tile)",
      defaults.frequency, 0.001, 100000.0));
  parameters.push_back(number_parameter(prefix + "octaves", "octaves",
                                        "octaves of the " + what +
                                            " (fractional: the last is weighted; fewer where "
                                            "the footprint is coarse)",
                                        defaults.octaves, 0.0, 24.0));
  parameters.push_back(number_parameter(
      prefix + "lacunarity", "",
      "frequency ratio between octaves of the " + what + " (tileable: rounded to an integer)",
      defaults.lacunarity, 1.01, 16.0));
  parameters.push_back(number_parameter(prefix + "gain", "",
                                        "amplitude ratio between octaves of the " + what,
                                        defaults.gain, 0.0, 1.0));
}

void add_warp_parameters(std::vector<ParameterInfo>& parameters, double amplitude,
                         double frequency) {
  parameters.push_back(number_parameter("warp_amplitude", "object units",
                                        "domain warp: displacement of the noise's lookup "
                                        "position (0 = off)",
                                        amplitude, 0.0, 100.0));
  parameters.push_back(number_parameter("warp_frequency", "cycles/unit",
                                        "domain warp: first-octave frequency of the warp "
                                        "noise (tileable: whole cycles per tile)",
                                        frequency, 0.001, 100000.0));
  parameters.push_back(number_parameter("warp_octaves", "octaves",
                                        "domain warp: octaves of the warp noise", 2.0, 0.0, 24.0));
}

NoiseSpec read_noise(ParameterReader& reader, const NoiseRecipe& recipe, double tile_period) {
  const std::string& p = recipe.prefix;
  NoiseSpec spec;
  spec.basis.kind = recipe.basis;
  spec.basis.dimensions = 3;
  spec.basis.seed = recipe.seed;
  spec.fractal.kind = recipe.fractal;
  spec.fractal.frequency = frequency_for_period(reader.number(p + "frequency"), tile_period);
  reader.adjust(p + "frequency", spec.fractal.frequency);
  if (recipe.single_octave) {
    spec.fractal.kind = Fractal::none;
    spec.fractal.octaves = 1.0;
  } else {
    spec.fractal.octaves = reader.number(p + "octaves");
    spec.fractal.lacunarity = lacunarity_for_period(reader.number(p + "lacunarity"), tile_period);
    spec.fractal.gain = reader.number(p + "gain");
    reader.adjust(p + "lacunarity", spec.fractal.lacunarity);
  }
  if (tile_period > 0.0) {
    const std::int32_t cells = cycles_per_period(spec.fractal.frequency, tile_period);
    spec.basis.period = {cells, cells, 0, 0};
  }
  if (recipe.warped) {
    spec.warp.amplitude = reader.number("warp_amplitude");
    spec.warp.frequency = frequency_for_period(reader.number("warp_frequency"), tile_period);
    spec.warp.octaves = reader.number("warp_octaves");
    reader.adjust("warp_frequency", spec.warp.frequency);
  }
  return spec;
}

void validate_noise(const ParameterReader& reader, const NoiseSpec& spec) {
  try {
    validate(spec);
  } catch (const std::invalid_argument& e) {
    throw core::Error(reader.generator(), e.what());
  }
}

}  // namespace texgen::procedural::solid_impl
