#pragma once
/// \file
/// Splitting a square image into a grid of regions, one job each (`texgen solid --tiles`),
/// which `texgen stitch` assembles again.

#include <string>
#include <vector>

#include "texgen/core/tile_domain.hpp"

namespace texgen::core {

/// One tile of a grid: its pixels in the full image and its place in the grid.
struct PlannedTile {
  PixelRegion region;
  int row = 0;  ///< 0 = top
  int column = 0;
  /// Folder name of the tile, "tile_r<row>_c<column>" with the numbers zero-padded to the
  /// grid's width ("tile_r03_c10" in a 16x16 grid), so the names sort in grid order.
  std::string folder;
};

/// `tiles_per_side`² tiles covering a `size`² image, row by row from the top-left; edges are
/// ceil(size / tiles_per_side) pixels except the last row's and column's, which take the rest.
/// Throws core::Error unless 1 <= tiles_per_side <= size and the grid has no empty tile.
std::vector<PlannedTile> plan_tiles(int size, int tiles_per_side);

}  // namespace texgen::core
