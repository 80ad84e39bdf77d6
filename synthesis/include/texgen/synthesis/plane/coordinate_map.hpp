#pragma once
/// \file
/// The result of synthesis: for every output texel, the exemplar texel it shows. Every
/// channel of the exemplar (colour, height, normal) is transferred through the same map.

#include <cstddef>
#include <vector>

#include <glm/vec2.hpp>

namespace texgen::synthesis {

/// A width x height grid of exemplar texel coordinates, row-major, row 0 at the top (as in
/// images). Each entry is (column, row) of an exemplar texel, inside the exemplar.
struct CoordinateMap {
  int width = 0;
  int height = 0;
  std::vector<glm::ivec2> texel;

  glm::ivec2& at(int x, int y) { return texel[static_cast<std::size_t>(y) * width + x]; }
  const glm::ivec2& at(int x, int y) const {
    return texel[static_cast<std::size_t>(y) * width + x];
  }
};

}  // namespace texgen::synthesis
