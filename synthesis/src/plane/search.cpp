#include "search.hpp"

#include "copy_regions.hpp"
#include "quality/float4.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace texgen::synthesis::plane {
namespace {

/// The float lanes of a neighbourhood row: whole Float4s, then a last one of which only
/// the first `tail` lanes belong to the row (the rest are the next samples).
struct RowShape {
  int whole = 0;  ///< Float4s wholly inside the row
  detail::Int4 tail_mask{0, 0, 0, 0};
};

RowShape row_shape(int row_floats) {
  RowShape shape;
  shape.whole = row_floats / 4;
  for (int k = 0; k < row_floats % 4; ++k) shape.tail_mask[k] = -1;
  return shape;
}

/// Squared distance between the rows at `a` and `b`, stopping once it reaches `bound`
/// (checked per row). The same sums, in the same order, as on the rows padded with zeros to
/// whole Float4s.
float distance(const float* a, int a_pitch, const float* b, int b_pitch, int rows,
               const RowShape& shape, float bound) {
  float sum = 0.0f;
  for (int r = 0; r < rows; ++r, a += a_pitch, b += b_pitch) {
    detail::Float4 acc{0.0f, 0.0f, 0.0f, 0.0f};
    int j = 0;
    for (int w = 0; w < shape.whole; ++w, j += 4) {
      const detail::Float4 d = detail::load4(a + j) - detail::load4(b + j);
      acc += d * d;
    }
    const detail::Int4 bits =
        reinterpret_cast<detail::Int4>(detail::load4(a + j) - detail::load4(b + j)) &
        shape.tail_mask;
    const detail::Float4 d = reinterpret_cast<detail::Float4>(bits);
    acc += d * d;
    sum += detail::horizontal_sum(acc);
    if (sum >= bound) return sum;
  }
  return sum;
}

/// The mosaic's colours with `radius` texels of periodic border on every side, so that the
/// neighbourhood of any position is `edge` contiguous rows (and row_stride spare floats).
struct Mosaic {
  std::vector<float> color;
  int pitch = 0;  ///< floats per row
  const float* rows(int x, int y) const {
    return &color[static_cast<std::size_t>(y) * static_cast<std::size_t>(pitch) +
                  static_cast<std::size_t>(x) * kFeatureChannels];
  }
};

Mosaic mosaic(const StackLevel& level, const LevelGrid& grid) {
  const int r = level.radius;
  const int width = grid.width + 2 * r, height = grid.height + 2 * r;
  Mosaic out;
  out.pitch = width * kFeatureChannels;
  out.color.resize(static_cast<std::size_t>(out.pitch) * static_cast<std::size_t>(height) +
                   static_cast<std::size_t>(level.row_stride));
  tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y < rows.end(); ++y) {
      float* v = &out.color[static_cast<std::size_t>(y) * static_cast<std::size_t>(out.pitch)];
      for (int x = 0; x < width; ++x) {
        const float* rgb = level.texel_color(grid.coord[grid.at(x - r, y - r)]);
        for (int k = 0; k < kFeatureChannels; ++k) *v++ = rgb[k];
      }
    }
  });
  return out;
}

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
  std::vector<float> penalty(level.centre_count());
  for (std::size_t i = 0; i < penalty.size(); ++i) {
    const float over = count[i] / expected - 1.0f;
    penalty[i] = over > 0.0f ? scale * over : 0.0f;
  }

  CopyRegions regions;
  if (controls.max_copy_area > 0.0) regions = copy_regions(level, grid);
  const float copy_scale = static_cast<float>(controls.copy_weight) * level.spread;
  const float copy_area = static_cast<float>(controls.max_copy_area);

  const std::vector<int> previous = grid.nearest;
  std::vector<int> next(grid.size());
  std::vector<float> next_cost(grid.size());
  const int centres = static_cast<int>(level.centre_count());
  const int s = level.spacing;
  const Mosaic image = mosaic(level, grid);
  const RowShape shape = row_shape(edge * kFeatureChannels);

  tbb::parallel_for(
      tbb::blocked_range<int>(0, grid.height), [&](const tbb::blocked_range<int>& rows) {
        for (int y = rows.begin(); y < rows.end(); ++y) {
          for (int x = 0; x < grid.width; ++x) {
            const float* query = image.rows(x, y);
            const std::size_t q = grid.at(x, y);
            int best = -1;
            float best_total = std::numeric_limits<float>::max(), best_cost = best_total;
            // The propagated candidates: each neighbour's nearest less the step, where that
            // is a valid centre, and the size of the verbatim region it would join.
            int propagated[4], joined[4];
            for (int k = 0; k < 4; ++k) {
              const glm::ivec2 e = kSteps[k];
              const std::size_t n = grid.at(x + e.x, y + e.y);
              const glm::ivec2 c = level.centre(previous[n]) - s * e;
              const bool valid = c.x >= level.margin && c.y >= level.margin &&
                                 c.x < level.margin + level.valid_width &&
                                 c.y < level.margin + level.valid_height;
              propagated[k] = valid ? level.index(c) : -1;
              joined[k] = valid && !regions.size.empty()
                              ? regions.size[static_cast<std::size_t>(regions.region[n])]
                              : 0;
            }
            // Cost of a candidate that keeps or joins a verbatim region past the limit.
            const auto region_cost = [&](int i) {
              if (regions.size.empty()) return 0.0f;
              int largest =
                  previous[q] == i ? regions.size[static_cast<std::size_t>(regions.region[q])] : 0;
              for (int k = 0; k < 4; ++k)
                if (propagated[k] == i) largest = std::max(largest, joined[k]);
              const float over = static_cast<float>(largest) / copy_area - 1.0f;
              return over > 0.0f ? copy_scale * over : 0.0f;
            };
            int tried[24];
            int tried_count = 0;
            const auto consider = [&](int i) {
              for (int t = 0; t < tried_count; ++t)
                if (tried[t] == i) return;
              if (tried_count < 24) tried[tried_count++] = i;
              const float extra = penalty[static_cast<std::size_t>(i)] + region_cost(i);
              if (extra >= best_total) return;
              const float d = distance(query, image.pitch, level.rows(i), level.sample_pitch, edge,
                                       shape, best_total - extra);
              if (d + extra < best_total) {
                best_total = d + extra;
                best_cost = d;
                best = i;
              }
            };
            consider(previous[q]);
            consider(level.index(grid.coord[q]));
            for (const int i : propagated)
              if (i >= 0) consider(i);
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
