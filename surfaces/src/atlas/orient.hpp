#pragma once
// Turning a flattened chart so that its bounding box has the least area (packs tighter).

#include "atlas/layout.hpp"

namespace texgen::surfaces::detail {

/// Rotates the chart's uvs (about any point; rotation only, so areas and orientation stay)
/// to the minimal-area bounding box over its convex hull's edge directions, then translates
/// them so that the box's lower-left corner is (0, 0).
void orient_to_minimal_box(ChartLayout& layout);

}  // namespace texgen::surfaces::detail
