#pragma once
// Flattening charts: one chart checked for validity, and a whole set split and redone until
// every part is valid.

#include <cstddef>
#include <vector>

#include "atlas/charts.hpp"
#include "atlas/faces.hpp"
#include "atlas/layout.hpp"
#include "texgen/core/progress.hpp"

namespace texgen::surfaces::detail {

/// Flattens `layout` (from make_chart_layout()) with LSCM and normalises it to object units;
/// false when the result is unusable: flipped, folded over itself, unsolvable, or with an L2
/// stretch above `max_stretch`. A one-face chart is laid out as itself and always valid.
bool flatten_chart(const AtlasFaces& table, ChartLayout& layout, double max_stretch);

/// Flattens every chart, splitting failures (split_chart()) and redoing their parts until all
/// are valid; counts the splits and advances `progress` by one unit per face laid out.
std::vector<ChartLayout> flatten_all(const AtlasFaces& table, std::vector<ChartFaces> pending,
                                     double max_stretch, std::size_t& splits,
                                     core::Progress& progress);

}  // namespace texgen::surfaces::detail
