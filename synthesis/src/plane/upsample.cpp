#include "upsample.hpp"

#include <algorithm>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace texgen::synthesis::plane {
namespace {

/// Runs body(y) for every row y in [0, height), in parallel.
template <class Body>
void for_rows(int height, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y < rows.end(); ++y) body(y);
  });
}

void coherent_guess(const StackLevel& level, LevelGrid& grid) {
  grid.nearest.resize(grid.size());
  grid.cost.resize(grid.size());
  for_rows(grid.height, [&](int y) {
    for (std::size_t i = grid.at(0, y); i < grid.at(0, y) + static_cast<std::size_t>(grid.width);
         ++i) {
      grid.nearest[i] = level.index(grid.coord[i]);
      grid.cost[i] = std::numeric_limits<float>::infinity();
    }
  });
}

}  // namespace

LevelGrid random_start(const StackLevel& level, int width, int height, std::uint64_t seed) {
  LevelGrid grid;
  grid.width = width;
  grid.height = height;
  grid.coord.resize(grid.size());
  // Blocks a neighbourhood wide, each a verbatim piece of the exemplar at a random place:
  // a start that already holds the exemplar's structures (a per-texel random start averages
  // them away in the first vote).
  const int block = 2 * level.radius + 1, s = level.spacing;
  const int blocks_x = (width + block - 1) / block;
  for_rows(height, [&](int y) {
    for (int x = 0; x < width; ++x) {
      const std::uint64_t h =
          mix(seed, 0x5157A27ULL, static_cast<std::uint64_t>((y / block) * blocks_x + x / block));
      const glm::ivec2 corner = level.centre(pick(h, static_cast<int>(level.centre_count())));
      const glm::ivec2 c =
          corner + s * glm::ivec2(x % block - level.radius, y % block - level.radius);
      grid.coord[grid.at(x, y)] = {std::clamp(c.x, 0, level.width - 1),
                                   std::clamp(c.y, 0, level.height - 1)};
    }
  });
  coherent_guess(level, grid);
  return grid;
}

LevelGrid upsample(const LevelGrid& coarse, const StackLevel& finer, int width, int height,
                   const JitterControls& jitter) {
  LevelGrid grid;
  grid.width = width;
  grid.height = height;
  grid.coord.resize(grid.size());
  const int s = finer.spacing, block = std::max(1, jitter.block);
  const int blocks_x = (width + block - 1) / block;
  for_rows(height, [&](int y) {
    for (int x = 0; x < width; ++x) {
      const int px = std::min(x / 2, coarse.width - 1), py = std::min(y / 2, coarse.height - 1);
      glm::ivec2 c = coarse.coord[coarse.at(px, py)] + s * glm::ivec2(x - 2 * px, y - 2 * py);
      if (jitter.amplitude > 0) {
        const std::uint64_t h = mix(jitter.seed, jitter.stream,
                                    static_cast<std::uint64_t>((y / block) * blocks_x + x / block));
        const int span = 2 * jitter.amplitude + 1;
        c += s *
             glm::ivec2(pick(h, span) - jitter.amplitude, pick(h >> 24, span) - jitter.amplitude);
      }
      c.x = std::clamp(c.x, 0, finer.width - 1);
      c.y = std::clamp(c.y, 0, finer.height - 1);
      grid.coord[grid.at(x, y)] = c;
    }
  });
  coherent_guess(finer, grid);
  return grid;
}

}  // namespace texgen::synthesis::plane
