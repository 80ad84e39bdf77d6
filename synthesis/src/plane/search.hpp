#pragma once
// One search pass: for every output position, the exemplar neighbourhood nearest to the
// mosaic's neighbourhood there, among coherent, propagated and random candidates.

#include <cstdint>

#include <vector>

#include "copy_regions.hpp"
#include "exemplar_stack.hpp"
#include "level_grid.hpp"

namespace texgen::synthesis::plane {

struct SearchControls {
  std::uint64_t seed = 1;
  std::uint64_t stream = 0;        ///< distinct per level and pass
  double occurrence_weight = 1.0;  ///< 0 = no penalty
  int random_samples = 1;          ///< uniform random candidates per position (at most 8)
  /// The random search halves its radius from half the exemplar down to this many texels.
  /// Radii 2 and 1 (what propagation mostly covers) cost 15 % of the time and changed the
  /// quality within seed noise (14 exemplars at 256^2: median coherence ratio 1.06 -> 1.03
  /// at seed 1, 1.08 -> 1.08 at seed 2; median copy 0.39 -> 0.41 and 0.41 -> 0.40).
  int smallest_radius = 4;
  /// Verbatim regions larger than this many positions make joining or keeping them cost
  /// more, in proportion to how far past it they are; 0 = no limit.
  double max_copy_area = 0.0;
  double copy_weight = 1.0;  ///< scale of that cost, in neighbourhood spreads
};

/// Scratch memory one pass leaves to the next (no allocation, page faults or zeroing per
/// pass); what it holds between passes means nothing.
struct SearchBuffers {
  std::vector<float> mosaic;   ///< the mosaic's colours, padded (see search.cpp)
  std::vector<float> penalty;  ///< occurrence penalty of every centre index
  std::vector<int> nearest;    ///< the pass's result, swapped into the grid
  std::vector<float> cost;     ///< likewise
  CopyRegions regions;
};

/// Reads grid.coord and grid.nearest, writes grid.nearest and grid.cost. Deterministic at
/// any thread count (every position reads the previous pass only).
void search_pass(const StackLevel& level, LevelGrid& grid, const SearchControls& controls,
                 SearchBuffers& buffers);

}  // namespace texgen::synthesis::plane
