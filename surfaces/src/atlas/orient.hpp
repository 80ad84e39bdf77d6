#pragma once
// Turning a flattened chart so that its bounding box has the least area (packs tighter).

#include <vector>

#include <glm/vec2.hpp>

#include "atlas/layout.hpp"

namespace texgen::surfaces::detail {

/// Rotates the chart's uvs (about any point; rotation only, so areas and orientation stay)
/// to the minimal-area bounding box over its convex hull's edge directions, then translates
/// them so that the box's lower-left corner is (0, 0).
void orient_to_minimal_box(ChartLayout& layout);

/// Area of the least-area bounding box of the points `uv` (0 when they span no area).
double minimal_box_area(const std::vector<glm::dvec2>& uv);

/// `uv` rotated counter-clockwise by `angle` radians, then translated so that its bounding
/// box's lower-left corner is (0, 0).
std::vector<glm::dvec2> rotated_to_origin(const std::vector<glm::dvec2>& uv, double angle);

}  // namespace texgen::surfaces::detail
