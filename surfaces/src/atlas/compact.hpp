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
std::vector<ChartLayout> split_sprawling_charts(const AtlasFaces& table,
                                                std::vector<ChartLayout> charts, double max_stretch,
                                                std::size_t& splits);

}  // namespace texgen::surfaces::detail
