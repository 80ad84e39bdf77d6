#pragma once
/// \file
/// The lattice-artefact figures (spectrum.hpp) of the solid patterns and presets: each is
/// baked as a 2D tile (the plane z = 0, extent 1, footprint one texel, as `texgen solid`
/// makes it by default) and its height map and basecolor luminance are measured.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "texgen/core/field.hpp"
#include "texgen/procedural/spectrum.hpp"

namespace texgen::procedural {

/// One solid texture to measure.
struct SpectrumCase {
  std::string name;     ///< "granite", "granite-grey", "marble (no veins)", ...
  std::string pattern;  ///< pattern name for make_solid
  nlohmann::json parameters = nlohmann::json::object();
  std::uint64_t seed = 0;
  /// The texture has a periodic part by design (marble's veins, wood's rings): its figures
  /// are reported, not held to the targets. Its "(no veins)"/"(no rings)" twin is.
  bool periodic_by_design = false;
};

/// Every pattern with its defaults and every shipped preset, in that order; marble and wood
/// cases each followed by a twin with the vein/ring frequency at its minimum (the noise and
/// its non-linear use as the pattern has them, away from the designed periodic term).
std::vector<SpectrumCase> spectrum_cases();

/// Figures of one texture's maps.
struct SolidSpectrum {
  SpectrumFigures height;     ///< of the height map as written (0.5 + h / (2 amplitude))
  SpectrumFigures luminance;  ///< of the basecolor's linear luminance
};

/// Bakes `field` as a size x size tile (size a power of two) with `threads` threads (0 = all)
/// and measures both maps.
SolidSpectrum measure_solid_spectrum(const core::Field& field, int size, int threads,
                                     const SpectrumOptions& options = {});

/// make_solid of the case, then measure_solid_spectrum.
SolidSpectrum measure_solid_spectrum(const SpectrumCase& spectrum_case, int size, int threads,
                                     const SpectrumOptions& options = {});

}  // namespace texgen::procedural
