#pragma once
// Splitting sprawling charts (arcs, rings, charts with big bays) into parts that fill their
// bounding boxes better, so the packer can place them tighter.

#include <cstddef>
#include <vector>

#include "atlas/faces.hpp"
#include "atlas/layout.hpp"

namespace texgen::surfaces::detail {

/// Splits (split_chart(), the cut then straightened with straighten_parts()) the charts of
/// `charts` (flattened, valid) that fill little of their least-area bounding box (arcs, rings,
/// bays) or hold a big share of the mesh's area, keeping a split when every part flattens
/// validly (flatten_chart() with `max_stretch`) and the parts' boxes are together at most a
/// little larger than the chart's (splits whose parts are far larger already in the chart's
/// own layout are not flattened); parts are tried again, for a few rounds. Deterministic
/// whatever the thread count; adds the kept splits to `splits`.
///
/// Charts too small for a split to pay are kept: under a share of the mesh's area, or
/// narrower than a few paddings at the map's expected density (`map_size`, `padding_texels`,
/// `texels_per_unit` as AtlasOptions has them; 0 = as dense as the map allows), where every
/// part's own ring of padding costs more than the box it saves.
struct SplitScale {
  int map_size = 1024;
  int padding_texels = 4;
  double texels_per_unit = 0.0;
};
std::vector<ChartLayout> split_sprawling_charts(const AtlasFaces& table,
                                                std::vector<ChartLayout> charts, double max_stretch,
                                                const SplitScale& scale, std::size_t& splits);

}  // namespace texgen::surfaces::detail
