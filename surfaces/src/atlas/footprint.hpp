#pragma once
// A chart's texel footprint at a given density: the mask of the texels its triangles touch.

#include "atlas/bitmask.hpp"
#include "atlas/layout.hpp"

namespace texgen::surfaces::detail {

/// Texels within this distance of a triangle count as touched, so that rounding of the final
/// uvs can never move a triangle into a texel the packer thought free.
inline constexpr double kFootprintMargin = 1e-3;

struct Footprint {
  int width = 0;    ///< texel columns [0, width)
  int height = 0;   ///< texel rows [0, height)
  BitMask mask;     ///< width x height, set = touched
  BitMask columns;  ///< mask transposed (height x width): row c holds column c of the mask
};

/// Width and height chart_footprint() gives, without rasterising.
struct FootprintSize {
  int width = 0;
  int height = 0;
};
FootprintSize footprint_size(const ChartLayout& layout, double texels_per_uv);

/// Conservative footprint of the chart's triangles with uvs scaled by `texels_per_uv` (the
/// chart's uvs start at (0, 0), see orient_to_minimal_box()). Texel (c, r) is [c, c+1) x
/// [r, r+1).
Footprint chart_footprint(const ChartLayout& layout, double texels_per_uv);

}  // namespace texgen::surfaces::detail
