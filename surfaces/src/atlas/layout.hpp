#pragma once
// One chart's flattening: its faces, its own copy of their vertices and a uv per vertex.

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "atlas/charts.hpp"
#include "atlas/faces.hpp"

namespace texgen::surfaces::detail {

struct ChartLayout {
  ChartFaces faces;                                   ///< OpenMesh face indices
  std::vector<std::uint32_t> vertices;                ///< mesh vertex of each local vertex
  std::vector<std::array<std::uint32_t, 3>> corners;  ///< local vertex of each face corner
  std::vector<glm::dvec2> uv;                         ///< per local vertex
};

/// Local vertices (in order of first use) and corners of `faces`; uvs all zero.
ChartLayout make_chart_layout(const AtlasFaces& table, const ChartFaces& faces);

/// Twice the signed uv area of face i of the layout.
double twice_uv_area(const ChartLayout& layout, std::size_t i);

}  // namespace texgen::surfaces::detail
