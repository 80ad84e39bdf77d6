#pragma once
// Growing charts after flattening: adjacent charts are merged while the merged chart still
// flattens validly, so charts reach the stretch limit instead of staying far below it.

#include <cstddef>
#include <vector>

#include "atlas/faces.hpp"
#include "atlas/layout.hpp"

namespace texgen::surfaces::detail {

/// Merges pairs of edge-adjacent charts of `charts` (each flattened and valid) whenever the
/// union flattens validly (flatten_chart() with `max_stretch`). Pairs are tried in rounds:
/// each round takes the candidate pairs best first (the share of the smaller chart's seam
/// the merge removes, edges counted by how flat they are, so seams stay on creases), at most
/// one pair per chart, and flattens them in parallel; a pair that fails is not tried again,
/// nor one whose union would hold more than a few percent of the mesh's area (big irregular
/// charts pack badly and are slow to flatten).
/// Charts holding degenerate faces are left alone. Deterministic whatever the thread count;
/// returns the charts (merged ones flattened anew) and counts the merges in `merges`.
std::vector<ChartLayout> merge_charts(const AtlasFaces& table, std::vector<ChartLayout> charts,
                                      double max_stretch, std::size_t& merges);

}  // namespace texgen::surfaces::detail
