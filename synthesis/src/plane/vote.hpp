#pragma once
// The vote: every output texel takes, among the coordinates proposed by the nearest
// neighbourhoods that cover it, the one whose colour is closest to their weighted mean
// (a discrete solve of the texture-optimisation energy, Han et al. 2006).

#include <vector>

#include "exemplar_stack.hpp"
#include "level_grid.hpp"

namespace texgen::synthesis::plane {

/// Scratch memory one vote leaves to the next.
struct VoteBuffers {
  std::vector<int> centres;       ///< texel indices of the nearest neighbourhoods' centres, padded
  std::vector<glm::ivec2> coord;  ///< the vote's result, swapped into the grid
};

/// Rewrites grid.coord from grid.nearest. Deterministic at any thread count.
void vote_pass(const StackLevel& level, LevelGrid& grid, VoteBuffers& buffers);

}  // namespace texgen::synthesis::plane
