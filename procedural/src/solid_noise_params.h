#pragma once
// The noise parameters patterns share (fractal sum, domain warp): their declarations and
// how they become a NoiseSpec, made periodic when the texture tiles.

#include <cstdint>
#include <string>
#include <vector>

#include "solid_parameters.h"
#include "texgen/procedural/noise.hpp"

namespace texgen::procedural::solid_impl {

/// Defaults of a fractal parameter group.
struct FractalDefaults {
  double frequency = 1.0;  ///< cycles/unit
  double octaves = 4.0;
  double lacunarity = 2.0;
  double gain = 0.5;
};

/// Declares `<prefix>frequency`, `<prefix>octaves`, `<prefix>lacunarity`, `<prefix>gain` of
/// the noise described as `what` (e.g. "turbulence noise").
void add_fractal_parameters(std::vector<ParameterInfo>& parameters, const std::string& prefix,
                            const std::string& what, const FractalDefaults& defaults);

/// Declares `warp_amplitude`, `warp_frequency`, `warp_octaves` (domain warp of the main noise).
void add_warp_parameters(std::vector<ParameterInfo>& parameters, double amplitude,
                         double frequency);

/// How a noise of a pattern is built.
struct NoiseRecipe {
  std::string prefix;  ///< parameter key prefix of its fractal group ("" or e.g. "detail_")
  Basis basis = Basis::gradient;
  Fractal fractal = Fractal::fbm;
  std::uint64_t seed = 0;
  bool warped = false;  ///< reads the warp_* group
  /// Fractal::none: reads only `<prefix>frequency` (one octave; no octaves/lacunarity/gain).
  bool single_octave = false;
};

/// The 3D NoiseSpec of `recipe` from the reader's values. With `tile_period` > 0, rounds
/// the frequencies and lacunarity (recording the adjustments in `reader`) and sets the x/y
/// lattice periods. The cellular fields of the spec are left at their defaults.
NoiseSpec read_noise(ParameterReader& reader, const NoiseRecipe& recipe, double tile_period);

/// Runs the noise API's validation; its complaint becomes a core::Error about `reader`'s
/// pattern.
void validate_noise(const ParameterReader& reader, const NoiseSpec& spec);

}  // namespace texgen::procedural::solid_impl
