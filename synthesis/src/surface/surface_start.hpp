#pragma once
// Where a surface level's coordinates start: the coarsest from patches (seed vertices with
// random exemplar coordinates, grown over the surface by a multi-source Dijkstra that carries
// each seed's coordinate along the edges), a finer one from the coarser level (each vertex
// takes the nearest coarse vertex's coordinate plus its offset in that vertex's frame).

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "plane/exemplar_stack.hpp"
#include "surface/surface_level.hpp"

namespace texgen::synthesis::surface {

/// Patches about `patch_texels` across (object units / texel_size) with random centres.
std::vector<glm::ivec2> patch_start(const SurfaceLevel& level, const plane::StackLevel& stack,
                                    double texel_size, double patch_texels, std::uint64_t seed);

/// The coarse level's coordinates carried to the fine level's vertices.
std::vector<glm::ivec2> upsample_coordinates(const SurfaceLevel& coarse,
                                             const std::vector<glm::ivec2>& coarse_coord,
                                             const SurfaceLevel& fine,
                                             const plane::StackLevel& fine_stack,
                                             double texel_size);

/// `c` rounded to the nearest texel and clamped into the stack level's valid centres.
glm::ivec2 valid_centre(const plane::StackLevel& stack, glm::dvec2 c);

}  // namespace texgen::synthesis::surface
