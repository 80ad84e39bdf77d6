#include "vote.hpp"

#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace texgen::synthesis::plane {

void vote_pass(const StackLevel& level, LevelGrid& grid) {
  const int r = level.radius, edge = 2 * r + 1, s = level.spacing;
  std::vector<glm::ivec2> next(grid.size());
  tbb::parallel_for(
      tbb::blocked_range<int>(0, grid.height), [&](const tbb::blocked_range<int>& rows) {
        std::vector<glm::ivec2> votes(static_cast<std::size_t>(edge * edge));
        for (int y = rows.begin(); y < rows.end(); ++y) {
          for (int x = 0; x < grid.width; ++x) {
            float mean[kFeatureChannels] = {0.0f, 0.0f, 0.0f};
            std::size_t n = 0;
            for (int dy = -r; dy <= r; ++dy)
              for (int dx = -r; dx <= r; ++dx, ++n) {
                // The neighbourhood centred at (x - dx, y - dy) covers this texel at offset (dx,
                // dy).
                const std::size_t q = grid.at(x - dx, y - dy);
                const glm::ivec2 v = level.centre(grid.nearest[q]) + s * glm::ivec2(dx, dy);
                votes[n] = v;
                const float* rgb = level.texel_color(v);
                for (int k = 0; k < kFeatureChannels; ++k) mean[k] += rgb[k];
              }
            for (float& m : mean) m /= static_cast<float>(n);
            float best = std::numeric_limits<float>::max();
            glm::ivec2 chosen = votes[0];
            for (std::size_t i = 0; i < n; ++i) {
              const float* rgb = level.texel_color(votes[i]);
              float d = 0.0f;
              for (int k = 0; k < kFeatureChannels; ++k)
                d += (rgb[k] - mean[k]) * (rgb[k] - mean[k]);
              if (d < best) {
                best = d;
                chosen = votes[i];
              }
            }
            next[grid.at(x, y)] = chosen;
          }
        }
      });
  grid.coord = std::move(next);
}

}  // namespace texgen::synthesis::plane
