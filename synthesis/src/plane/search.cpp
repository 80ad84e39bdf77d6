#include "search.hpp"

#include "copy_regions.hpp"
#include "neighbourhood_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace texgen::synthesis::plane {
namespace {

/// Usage count of every exemplar neighbourhood by the previous pass.
std::vector<float> usage(const StackLevel& level, const LevelGrid& grid) {
  std::vector<float> count(level.centre_count(), 0.0f);
  for (int i : grid.nearest) count[static_cast<std::size_t>(i)] += 1.0f;
  return count;
}

/// The four grid neighbours.
constexpr glm::ivec2 kSteps[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};

}  // namespace

void search_pass(const StackLevel& level, LevelGrid& grid, const SearchControls& controls) {
  const int r = level.radius, edge = 2 * r + 1;
  const std::vector<float> count = usage(level, grid);
  const float expected = static_cast<float>(grid.size()) / static_cast<float>(level.centre_count());
  // A neighbourhood used twice as often as the average costs a tenth of the exemplar's
  // neighbourhood spread times the weight.
  const float scale = static_cast<float>(0.1 * controls.occurrence_weight) * level.spread;
  const auto penalty = [&](int i) {
    const float over = count[static_cast<std::size_t>(i)] / expected - 1.0f;
    return over > 0.0f ? scale * over : 0.0f;
  };

  CopyRegions regions;
  if (controls.max_copy_area > 0.0) regions = copy_regions(level, grid);
  const float copy_scale = static_cast<float>(controls.copy_weight) * level.spread;
  const float copy_area = static_cast<float>(controls.max_copy_area);

  const std::vector<int> previous = grid.nearest;
  std::vector<int> next(grid.size());
  std::vector<float> next_cost(grid.size());
  const int centres = static_cast<int>(level.centre_count());
  const int s = level.spacing;

  tbb::parallel_for(
      tbb::blocked_range<int>(0, grid.height), [&](const tbb::blocked_range<int>& rows) {
        std::vector<float> query(static_cast<std::size_t>(level.dim), 0.0f);
        for (int y = rows.begin(); y < rows.end(); ++y) {
          for (int x = 0; x < grid.width; ++x) {
            for (int dy = -r; dy <= r; ++dy) {
              float* v = query.data() + (dy + r) * level.row_stride;
              for (int dx = -r; dx <= r; ++dx) {
                const float* rgb = level.texel_color(grid.coord[grid.at(x + dx, y + dy)]);
                for (int k = 0; k < kFeatureChannels; ++k) *v++ = rgb[k];
              }
            }
            const std::size_t q = grid.at(x, y);
            int best = -1;
            float best_total = std::numeric_limits<float>::max(), best_cost = best_total;
            // Cost of a candidate that keeps or joins a verbatim region past the limit.
            const auto region_cost = [&](int i) {
              if (regions.size.empty()) return 0.0f;
              const glm::ivec2 c = level.centre(i);
              int largest = 0;
              if (previous[q] == i)
                largest = regions.size[static_cast<std::size_t>(regions.region[q])];
              for (const glm::ivec2 e : kSteps) {
                const std::size_t n = grid.at(x + e.x, y + e.y);
                if (level.centre(previous[n]) == c + s * e)
                  largest =
                      std::max(largest, regions.size[static_cast<std::size_t>(regions.region[n])]);
              }
              const float over = static_cast<float>(largest) / copy_area - 1.0f;
              return over > 0.0f ? copy_scale * over : 0.0f;
            };
            int tried[24];
            int tried_count = 0;
            const auto consider = [&](int i) {
              for (int t = 0; t < tried_count; ++t)
                if (tried[t] == i) return;
              if (tried_count < 24) tried[tried_count++] = i;
              const float extra = penalty(i) + region_cost(i);
              if (extra >= best_total) return;
              const float d = neighbourhood_distance(query.data(), level.vector(i), edge,
                                                     level.row_stride, best_total - extra);
              if (d + extra < best_total) {
                best_total = d + extra;
                best_cost = d;
                best = i;
              }
            };
            consider(previous[q]);
            consider(level.index(grid.coord[q]));
            for (const glm::ivec2 e : kSteps) {
              const glm::ivec2 c = level.centre(previous[grid.at(x + e.x, y + e.y)]) - s * e;
              if (c.x >= level.margin && c.y >= level.margin &&
                  c.x < level.margin + level.valid_width && c.y < level.margin + level.valid_height)
                consider(level.index(c));
            }
            std::uint64_t sample = 0;
            for (int k = 0; k < controls.random_samples; ++k)
              consider(pick(mix(controls.seed, controls.stream, q * 64 + sample++), centres));
            // Random search around the best, radius halving (PatchMatch).
            for (int radius = std::max(level.valid_width, level.valid_height) / 2; radius >= 1;
                 radius /= 2) {
              const glm::ivec2 c = level.centre(best);
              const std::uint64_t h = mix(controls.seed, controls.stream, q * 64 + sample++);
              const glm::ivec2 t{c.x + pick(h, 2 * radius + 1) - radius,
                                 c.y + pick(h >> 20, 2 * radius + 1) - radius};
              consider(level.index(t));
            }
            next[q] = best;
            next_cost[q] = best_cost;
          }
        }
      });
  grid.nearest = std::move(next);
  grid.cost = std::move(next_cost);
}

}  // namespace texgen::synthesis::plane
