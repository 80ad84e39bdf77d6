#include "vote.hpp"

#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "quality/float4.hpp"

namespace texgen::synthesis::plane {

void vote_pass(const StackLevel& level, LevelGrid& grid, VoteBuffers& buffers) {
  const int r = level.radius, edge = 2 * r + 1, s = level.spacing;
  // The centres of the nearest neighbourhoods, with r positions of periodic border on every
  // side (no wrap in the loop below).
  const int padded_width = grid.width + 2 * r, padded_height = grid.height + 2 * r;
  std::vector<glm::ivec2>& centre = buffers.centres;
  centre.resize(static_cast<std::size_t>(padded_width) * static_cast<std::size_t>(padded_height));
  tbb::parallel_for(
      tbb::blocked_range<int>(0, padded_height), [&](const tbb::blocked_range<int>& rows) {
        for (int y = rows.begin(); y < rows.end(); ++y)
          for (int x = 0; x < padded_width; ++x)
            centre[static_cast<std::size_t>(y) * static_cast<std::size_t>(padded_width) +
                   static_cast<std::size_t>(x)] = level.centre(grid.nearest[grid.at(x - r, y - r)]);
      });
  std::vector<glm::ivec2>& next = buffers.coord;
  next.resize(grid.size());
  tbb::parallel_for(
      tbb::blocked_range<int>(0, grid.height), [&](const tbb::blocked_range<int>& rows) {
        const std::size_t count = static_cast<std::size_t>(edge * edge);
        std::vector<glm::ivec2> votes(count);
        std::vector<detail::Float4> colors(count);
        const detail::Float4 n = {1.0f, 1.0f, 1.0f, 1.0f};
        const detail::Float4 votes_count = static_cast<float>(count) * n;
        for (int y = rows.begin(); y < rows.end(); ++y) {
          for (int x = 0; x < grid.width; ++x) {
            detail::Float4 mean{0.0f, 0.0f, 0.0f, 0.0f};
            std::size_t i = 0;
            for (int dy = -r; dy <= r; ++dy) {
              // The neighbourhood centred at (x - dx, y - dy) covers this texel at offset (dx,
              // dy).
              const glm::ivec2* row = &centre[static_cast<std::size_t>(y - dy + r) *
                                                  static_cast<std::size_t>(padded_width) +
                                              static_cast<std::size_t>(x + r)];
              for (int dx = -r; dx <= r; ++dx, ++i) {
                const glm::ivec2 v = row[-dx] + s * glm::ivec2(dx, dy);
                votes[i] = v;
                colors[i] = detail::load4(level.texel_color4(v));
                mean += colors[i];
              }
            }
            mean /= votes_count;
            float best = std::numeric_limits<float>::max();
            glm::ivec2 chosen = votes[0];
            for (i = 0; i < count; ++i) {
              const detail::Float4 d = colors[i] - mean;
              const detail::Float4 d2 = d * d;
              const float distance = (d2[0] + d2[1]) + d2[2];
              if (distance < best) {
                best = distance;
                chosen = votes[i];
              }
            }
            next[grid.at(x, y)] = chosen;
          }
        }
      });
  grid.coord.swap(next);
}

}  // namespace texgen::synthesis::plane
