// Preset files (procedural::load_solid_preset; reaction-diffusion presets share the reader)
// on arbitrary bytes, then the generator they name built from their parameters: make_solid
// (and a few evaluations) or rd::make_system.

#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "parameters_support.hpp"
#include "texgen/procedural/presets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = texgen::fuzz::write_input(data, size, "preset.json");
  texgen::procedural::Preset preset;
  try {
    preset = texgen::procedural::load_solid_preset(path.string());
  } catch (const texgen::core::Error&) {
    return 0;
  }
  const bool tileable = size % 2 == 1;  // both paths of make_solid, decided by the input
  texgen::fuzz::build_generator(preset.pattern, preset.parameters, preset.seed.value_or(0),
                                tileable);
  return 0;
}
