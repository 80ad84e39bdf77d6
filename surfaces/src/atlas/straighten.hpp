#pragma once
// Straightening the boundaries between charts: faces sticking into a neighbouring chart (teeth
// of a jagged boundary) move over to it when that shortens the seams.

#include <vector>

#include "atlas/charts.hpp"
#include "atlas/faces.hpp"

namespace texgen::surfaces::detail {

/// Straightens the boundaries between charts: a face that shares a longer stretch of edge
/// with one other chart than with its own (a tooth sticking into it) moves over, when that
/// shortens the seams. Keeps every chart edge-connected (a face moves only when at most one
/// of its neighbours is in its own chart); charts left empty are dropped. Deterministic.
void straighten_boundaries(const AtlasFaces& table, std::vector<ChartFaces>& charts);

/// straighten_boundaries() between the parts of one cut chart (disjoint, each edge-connected),
/// at a cost that grows with the parts' size instead of the mesh's: faces outside the parts
/// count as mesh border. Parts left empty are dropped; each part's faces come out in
/// increasing order.
void straighten_parts(const AtlasFaces& table, std::vector<ChartFaces>& parts);

}  // namespace texgen::surfaces::detail
