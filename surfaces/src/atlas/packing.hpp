#pragma once
// Packing flattened charts into one square map at one common texel density.

#include <vector>

#include "atlas/layout.hpp"

namespace texgen::surfaces::detail {

struct PackOptions {
  int map_size = 2048;           ///< texels per side
  int padding = 4;               ///< empty texels between charts and to the border
  double texels_per_unit = 0.0;  ///< > 0 fixed density; 0 = the largest that fits
};

struct PackResult {
  double texels_per_unit = 0.0;  ///< the density used (texels per chart uv unit)
  int attempts = 0;              ///< packings tried while searching the density
};

/// Turns every chart (uvs in object units) to its minimal bounding box, then packs them at
/// one density with a bit-mask packer over their texel footprints, trying 8 orientations per
/// chart (the minimal box and 45 degrees from it, each in 4 quarter turns); with
/// options.texels_per_unit == 0 the density is the largest found that fits: bisection on a map
/// of half the size (for maps >= 256 texels), then the real map at that estimate and in small
/// steps up while the charts fit, or down until they do (the greedy packer is not monotonic
/// in the density, so the search stops at the first change). Rewrites the uvs into [0, 1]^2 (texel
/// / map_size). Throws core::Error when the charts do not fit at the fixed density, or at any
/// density.
PackResult pack_charts(std::vector<ChartLayout>& charts, const PackOptions& options);

}  // namespace texgen::surfaces::detail
