#pragma once
// Search on a surface level: every vertex's exemplar coordinate replaced by the exemplar
// neighbourhood nearest to the neighbourhood gathered around it, among coherent, random and
// random-search candidates, under an occurrence penalty.

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "plane/exemplar_stack.hpp"
#include "surface/neighbourhood_tables.hpp"

namespace texgen::synthesis::surface {

struct SurfaceSearchControls {
  std::uint64_t seed = 1;
  std::uint64_t stream = 0;        ///< distinct per level and pass
  double occurrence_weight = 1.0;  ///< 0 = no penalty
};

/// The neighbourhood of vertex `v` under coordinates `coord` into `out` (edge rows of edge
/// RGB samples, contiguous), colours bilinear in the level's blurred exemplar, clamped to its
/// edges.
void gather_neighbourhood(const plane::StackLevel& level, const NeighbourhoodTables& tables,
                          const std::vector<glm::ivec2>& coord, int v, float* out);

/// One Jacobi pass: reads `coord`, writes the new coordinates (valid centres) into `coord`
/// and each vertex's squared distance (no penalty) into `cost`. Deterministic at any
/// thread count.
void surface_search_pass(const plane::StackLevel& level, const NeighbourhoodTables& tables,
                         std::vector<glm::ivec2>& coord, std::vector<float>& cost,
                         const SurfaceSearchControls& controls);

}  // namespace texgen::synthesis::surface
