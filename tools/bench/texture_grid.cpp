#include "texture_grid.hpp"

#include <cmath>

namespace texgen::bench {

TextureGrid make_texture_grid(std::size_t count, double z) {
  const auto width = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(count))));
  const auto rows = (count + width - 1) / width;
  TextureGrid grid;
  grid.x.resize(count);
  grid.y.resize(count);
  grid.z.assign(count, z);
  for (std::size_t i = 0; i < count; ++i) {
    grid.x[i] = (static_cast<double>(i % width) + 0.5) / static_cast<double>(width);
    grid.y[i] = (static_cast<double>(i / width) + 0.5) / static_cast<double>(rows);
  }
  return grid;
}

}  // namespace texgen::bench
