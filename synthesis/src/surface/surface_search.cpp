#include "surface/surface_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "plane/level_grid.hpp"

namespace texgen::synthesis::surface {
namespace {

/// Squared distance between a gathered neighbourhood (edge rows of edge RGB samples,
/// contiguous) and exemplar neighbourhood `i`, stopping once a row takes it past `bound`.
float distance_to(const plane::StackLevel& level, const float* query, int i, float bound) {
  const int edge = 2 * level.radius + 1, row = edge * plane::kFeatureChannels;
  const float* c = level.rows(i);
  float sum = 0.0f;
  for (int r = 0; r < edge; ++r, query += row, c += level.sample_pitch) {
    float acc = 0.0f;
    for (int j = 0; j < row; ++j) {
      const float d = query[j] - c[j];
      acc += d * d;
    }
    sum += acc;
    if (sum >= bound) return sum;
  }
  return sum;
}

bool inside_valid(const plane::StackLevel& level, glm::ivec2 c) {
  return c.x >= level.margin && c.y >= level.margin && c.x < level.margin + level.valid_width &&
         c.y < level.margin + level.valid_height;
}

}  // namespace

void gather_neighbourhood(const plane::StackLevel& level, const NeighbourhoodTables& tables,
                          const std::vector<glm::ivec2>& coord, int v, float* out) {
  const int edge = 2 * level.radius + 1;
  const std::size_t base = static_cast<std::size_t>(v) * static_cast<std::size_t>(tables.samples);
  const float max_x = static_cast<float>(level.width - 1);
  const float max_y = static_cast<float>(level.height - 1);
  for (int row = 0; row < edge; ++row) {
    float* o = out + row * edge * plane::kFeatureChannels;
    for (int col = 0; col < edge; ++col) {
      const std::size_t s = base + static_cast<std::size_t>(row * edge + col);
      const glm::ivec2 c = coord[static_cast<std::size_t>(tables.sample_vertex[s])];
      const float x = std::clamp(static_cast<float>(c.x) + tables.sample_offset[s].x, 0.0f, max_x);
      const float y = std::clamp(static_cast<float>(c.y) + tables.sample_offset[s].y, 0.0f, max_y);
      const int x0 = std::min(static_cast<int>(x), level.width - 2 < 0 ? 0 : level.width - 2);
      const int y0 = std::min(static_cast<int>(y), level.height - 2 < 0 ? 0 : level.height - 2);
      const float fx = x - static_cast<float>(x0), fy = y - static_cast<float>(y0);
      const float* p00 = level.texel_color({x0, y0});
      const float* p10 = level.texel_color({x0 + 1, y0});
      const float* p01 = level.texel_color({x0, y0 + 1});
      const float* p11 = level.texel_color({x0 + 1, y0 + 1});
      for (int k = 0; k < plane::kFeatureChannels; ++k) {
        const float top = p00[k] + (p10[k] - p00[k]) * fx;
        const float bottom = p01[k] + (p11[k] - p01[k]) * fx;
        *o++ = top + (bottom - top) * fy;
      }
    }
  }
}

void surface_search_pass(const plane::StackLevel& level, const NeighbourhoodTables& tables,
                         std::vector<glm::ivec2>& coord, std::vector<float>& cost,
                         const SurfaceSearchControls& controls) {
  const int n = static_cast<int>(coord.size());
  const int centres = static_cast<int>(level.centre_count());
  const int edge = 2 * level.radius + 1;
  std::vector<float> count(level.centre_count(), 0.0f);
  for (const glm::ivec2 c : coord) count[static_cast<std::size_t>(level.index(c))] += 1.0f;
  const float expected = std::max(1.0f, static_cast<float>(n) / static_cast<float>(centres));
  const float scale = static_cast<float>(0.1 * controls.occurrence_weight) * level.spread;

  const std::vector<glm::ivec2> previous = coord;
  cost.assign(static_cast<std::size_t>(n), 0.0f);
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 64), [&](const tbb::blocked_range<int>& range) {
    std::vector<float> query(static_cast<std::size_t>(edge * edge * plane::kFeatureChannels));
    for (int v = range.begin(); v < range.end(); ++v) {
      const auto vi = static_cast<std::size_t>(v);
      gather_neighbourhood(level, tables, previous, v, query.data());
      const int own = level.index(previous[vi]);
      int best = own;
      float best_total = std::numeric_limits<float>::max(), best_cost = best_total;
      int tried[32];
      int tried_count = 0;
      const auto consider = [&](int i) {
        for (int t = 0; t < tried_count; ++t)
          if (tried[t] == i) return;
        if (tried_count < 32) tried[tried_count++] = i;
        // Others' use of the candidate, beyond the average, costs a tenth of a spread each.
        const float others = count[static_cast<std::size_t>(i)] - (i == own ? 1.0f : 0.0f);
        const float over = (others + 1.0f) / expected - 1.0f;
        const float extra = over > 0.0f ? scale * over : 0.0f;
        if (extra >= best_total) return;
        const float d = distance_to(level, query.data(), i, best_total - extra);
        if (d + extra < best_total) {
          best_total = d + extra;
          best_cost = d;
          best = i;
        }
      };
      consider(own);
      for (int k = tables.candidate_start[vi]; k < tables.candidate_start[vi + 1]; ++k) {
        const glm::ivec2 c = previous[static_cast<std::size_t>(
            tables.candidate_vertex[static_cast<std::size_t>(k)])];
        const glm::vec2 o = tables.candidate_offset[static_cast<std::size_t>(k)];
        const glm::ivec2 t{c.x + static_cast<int>(std::lround(o.x)),
                           c.y + static_cast<int>(std::lround(o.y))};
        if (inside_valid(level, t)) consider(level.index(t));
      }
      std::uint64_t sample = 0;
      const auto hash = [&] {
        return plane::mix(controls.seed, controls.stream,
                          static_cast<std::uint64_t>(v) * 64 + sample++);
      };
      consider(plane::pick(hash(), centres));
      for (int radius = std::max(level.valid_width, level.valid_height) / 2; radius >= 1;
           radius /= 2) {
        const glm::ivec2 c = level.centre(best);
        const std::uint64_t h = hash();
        consider(level.index({c.x + plane::pick(h, 2 * radius + 1) - radius,
                              c.y + plane::pick(h >> 20, 2 * radius + 1) - radius}));
      }
      coord[vi] = level.centre(best);
      cost[vi] = best_cost;
    }
  });
}

}  // namespace texgen::synthesis::surface
