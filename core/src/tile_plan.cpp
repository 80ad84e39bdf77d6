// plan_tiles: an N x N grid of regions over a square image.

#include "texgen/core/tile_plan.hpp"

#include <cstdio>

#include "texgen/core/error.hpp"

namespace texgen::core {

std::vector<PlannedTile> plan_tiles(int size, int tiles_per_side) {
  const std::string what = "--tiles " + std::to_string(tiles_per_side);
  if (tiles_per_side < 1 || tiles_per_side > size) {
    throw Error(what, "must be 1.." + std::to_string(size) + " tiles per side for a " +
                          std::to_string(size) + " px image");
  }
  const int edge = (size + tiles_per_side - 1) / tiles_per_side;
  if (edge * (tiles_per_side - 1) >= size) {
    throw Error(what, "would leave empty tiles: " + std::to_string(tiles_per_side) + " tiles of " +
                          std::to_string(edge) + " px overrun " + std::to_string(size) +
                          " px; choose fewer tiles");
  }
  const int digits = static_cast<int>(std::to_string(tiles_per_side - 1).size());
  std::vector<PlannedTile> tiles;
  for (int row = 0; row < tiles_per_side; ++row) {
    for (int column = 0; column < tiles_per_side; ++column) {
      PlannedTile tile;
      tile.row = row;
      tile.column = column;
      tile.region.x = column * edge;
      tile.region.y = row * edge;
      tile.region.width = column + 1 == tiles_per_side ? size - tile.region.x : edge;
      tile.region.height = row + 1 == tiles_per_side ? size - tile.region.y : edge;
      char name[64];
      std::snprintf(name, sizeof name, "tile_r%0*d_c%0*d", digits, row, digits, column);
      tile.folder = name;
      tiles.push_back(tile);
    }
  }
  return tiles;
}

}  // namespace texgen::core
