#pragma once
// Whether a flattened chart folds over itself: LSCM can lay a chart out with every triangle
// positively oriented and still put two far-apart parts of it on the same uvs.

#include "atlas/layout.hpp"

namespace texgen::surfaces::detail {

/// True when two boundary edges of the chart's uv layout cross or touch (edges sharing a
/// vertex excepted). With no flipped triangle (measure_chart), a chart whose boundary does not
/// cross itself covers no uv twice, so this finds every overlap of a disk-like chart; it also
/// catches the folds of charts with holes that cross a boundary, which are the ones seen.
bool chart_boundary_crosses_itself(const ChartLayout& layout);

}  // namespace texgen::surfaces::detail
