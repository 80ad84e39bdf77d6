#pragma once
// Verbatim regions of a nearest-neighbour field: 4-connected runs of output positions whose
// nearest exemplar neighbourhoods sit at one constant offset (the exemplar copied as is).

#include <vector>

#include "exemplar_stack.hpp"
#include "level_grid.hpp"

namespace texgen::synthesis::plane {

struct CopyRegions {
  std::vector<int> region;  ///< region id of every position
  std::vector<int> size;    ///< positions in the region of every position
  std::vector<int> parent;  ///< scratch: the union-find links
  std::vector<int> count;   ///< scratch: positions per region id
};

/// Regions of grid.nearest (periodic: runs continue across the edges), into `out` (its
/// vectors are reused). A region's id is its lowest position index.
void copy_regions(const StackLevel& level, const LevelGrid& grid, CopyRegions& out);

}  // namespace texgen::synthesis::plane
