#pragma once
// Cutting the mesh into charts: growing them from seed faces, and splitting one in two when
// it cannot be flattened well.

#include <cstdint>
#include <vector>

#include "atlas/faces.hpp"

namespace texgen::surfaces::detail {

/// A chart: the (OpenMesh) indices of its faces, edge-connected.
using ChartFaces = std::vector<std::uint32_t>;

/// Grows charts over every present, non-degenerate face. A chart starts at a seed face and
/// takes neighbours cheapest first (cost: deviation from the chart's mean normal, boundary
/// growth and distance from the chart's centre, so charts come out compact), accepting only
/// faces within `max_normal_deviation_rad` of the mean normal. New seeds are the faces the
/// previous chart refused, so charts tile the surface front by front. Deterministic.
std::vector<ChartFaces> grow_charts(const AtlasFaces& table, double max_normal_deviation_rad);

/// Splits a chart of >= 2 faces into edge-connected parts (two, or more when the halves are
/// not connected): faces go to the nearer (along the surface) of two far-apart seed faces.
std::vector<ChartFaces> split_chart(const AtlasFaces& table, const ChartFaces& chart);

/// The edge-connected components of `faces` (each in increasing face order, components
/// ordered by their smallest face).
std::vector<ChartFaces> connected_parts(const AtlasFaces& table, const ChartFaces& faces);

}  // namespace texgen::surfaces::detail
