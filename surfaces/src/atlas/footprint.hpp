#pragma once
// A chart's texel footprint at a given density: the mask of the texels its triangles touch.

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "atlas/bitmask.hpp"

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
FootprintSize footprint_size(const std::vector<glm::dvec2>& uv, double texels_per_uv);

/// The chart's outline: the edges (local vertex pairs, lower index first, sorted) that an odd
/// number of its triangles (`corners` of a ChartLayout) have, i.e. its boundary loops.
std::vector<std::array<std::uint32_t, 2>> chart_outline(
    const std::vector<std::array<std::uint32_t, 3>>& corners);

/// Conservative footprint of a chart's triangles at the uvs `uv` (one per local vertex,
/// starting at (0, 0), see orient_to_minimal_box()) scaled by `texels_per_uv`: every texel
/// within kFootprintMargin of a triangle. Texel (c, r) is [c, c+1) x [r, r+1). Made from the
/// chart's `outline` (chart_outline()): the texels it touches, and those whose centre it
/// encloses; the same texels as rasterising every triangle when the chart is a valid
/// flattening (no flipped triangle, outline not crossing itself), at a cost that grows with
/// the outline's length instead of the chart's area.
Footprint chart_footprint(const std::vector<std::array<std::uint32_t, 2>>& outline,
                          const std::vector<glm::dvec2>& uv, double texels_per_uv);

}  // namespace texgen::surfaces::detail
