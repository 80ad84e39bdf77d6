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

/// The mosaic's colours with `radius` texels of periodic border on every side, so that the
/// neighbourhood of any position is `edge` contiguous rows (and row_reach spare floats).
struct Mosaic {
  const float* color = nullptr;
  int pitch = 0;  ///< floats per row
  const float* rows(int x, int y) const {
    return color + static_cast<std::size_t>(y) * static_cast<std::size_t>(pitch) +
           static_cast<std::size_t>(x) * kFeatureChannels;
  }
};

Mosaic mosaic(const StackLevel& level, const LevelGrid& grid, std::vector<float>& color) {
  const int r = level.radius;
  const int width = grid.width + 2 * r, height = grid.height + 2 * r;
  const int pitch = width * kFeatureChannels;
  color.resize(static_cast<std::size_t>(pitch) * static_cast<std::size_t>(height) +
               static_cast<std::size_t>(level.row_reach));
  tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y < rows.end(); ++y) {
      float* v = &color[static_cast<std::size_t>(y) * static_cast<std::size_t>(pitch)];
      for (int x = 0; x < width; ++x) {
        const float* rgb = level.texel_color(grid.coord[grid.at(x - r, y - r)]);
        for (int k = 0; k < kFeatureChannels; ++k) *v++ = rgb[k];
      }
    }
  });
  return {color.data(), pitch};
}

/// The four grid neighbours.
constexpr glm::ivec2 kSteps[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};

/// Random-search steps (radius halving from half the exemplar: 14 reach 16384 texels) and
/// uniform random candidates at most; candidates per position at most.
constexpr int kMaxSteps = 14;
constexpr int kMaxRandomSamples = 8;
constexpr int kMaxCandidates = 6 + kMaxRandomSamples + kMaxSteps;

/// What one pass reads, and where it writes.
struct Pass {
  const StackLevel& level;
  const LevelGrid& grid;
  const SearchControls& controls;
  const Mosaic& image;
  const std::vector<float>& penalty;  ///< occurrence penalty of every centre index
  const CopyRegions& regions;         ///< empty: no region cost
  float copy_scale = 0.0f, copy_area = 0.0f;
  std::vector<int>& next;
  std::vector<float>& next_cost;
};

/// Squared distance between the `rows` rows at `a` and `b`. A row is `whole` Float8s and one
/// more whose lanes outside `tail` are ignored. Lane sums of each row's Float8s in order, of
/// the rows in order, then of the two halves, then (0 + 1) + (2 + 3). No early exit: a
/// bound checked per row cost more in mispredicted branches than the rows it saved.
[[gnu::always_inline]] inline float distance(const float* a, int a_pitch, const float* b,
                                             int b_pitch, int rows, int whole,
                                             const detail::Int8& tail) {
  detail::Float8 sum{};
  for (int r = 0; r < rows; ++r, a += a_pitch, b += b_pitch) {
    detail::Float8 acc{}, u, v;
    int j = 0;
    for (int w = 0; w < whole; ++w, j += 8) {
      detail::load8(u, a + j);
      detail::load8(v, b + j);
      const detail::Float8 d = u - v;
      acc += d * d;
    }
    detail::load8(u, a + j);
    detail::load8(v, b + j);
    const detail::Float8 d =
        reinterpret_cast<detail::Float8>(reinterpret_cast<detail::Int8>(u - v) & tail);
    acc += d * d;
    sum += acc;
  }
  const detail::Float4 half =
      __builtin_shufflevector(sum, sum, 0, 1, 2, 3) + __builtin_shufflevector(sum, sum, 4, 5, 6, 7);
  return detail::horizontal_sum(half);
}

/// Searches rows [begin, end) of the grid for neighbourhoods of edge kEdge (0: any, read
/// from the level; a fixed edge lets the compiler unroll the distance).
template <int kEdge>
[[gnu::always_inline]] inline void search_rows_of(const Pass& pass, int begin, int end) {
  const StackLevel& level = pass.level;
  const LevelGrid& grid = pass.grid;
  const SearchControls& controls = pass.controls;
  const std::vector<int>& previous = grid.nearest;
  const CopyRegions& regions = pass.regions;
  const int edge = kEdge > 0 ? kEdge : 2 * level.radius + 1;
  const int row_floats = edge * kFeatureChannels;
  const int whole = row_floats / 8;
  detail::Int8 tail{};
  for (int k = 0; k < row_floats % 8; ++k) tail[k] = -1;
  const int centres = static_cast<int>(level.centre_count());
  const int s = level.spacing;
  const int random_samples = std::min(controls.random_samples, kMaxRandomSamples);
  int radii[kMaxSteps];
  int steps = 0;
  for (int radius = std::max(level.valid_width, level.valid_height) / 2;
       radius >= std::max(1, controls.smallest_radius) && steps < kMaxSteps; radius /= 2)
    radii[steps++] = radius;
  for (int y = begin; y < end; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      const float* query = pass.image.rows(x, y);
      const std::size_t q = grid.at(x, y);
      int best = -1;
      float best_total = std::numeric_limits<float>::max(), best_cost = best_total;
      // The cost of keeping or joining a verbatim region of `size` positions: none up to the
      // limit, then in proportion to how far past it.
      const bool limited = !regions.size.empty();
      const auto over_cost = [&](int size) {
        const float over = static_cast<float>(size) / pass.copy_area - 1.0f;
        return over > 0.0f ? pass.copy_scale * over : 0.0f;
      };
      // The propagated candidates: each neighbour's nearest less the step, where that is a
      // valid centre, and the cost of joining the verbatim region it belongs to.
      int propagated[4];
      float joined[4];
      for (int k = 0; k < 4; ++k) {
        const glm::ivec2 e = kSteps[k];
        const std::size_t n = grid.at(x + e.x, y + e.y);
        const glm::ivec2 c = level.centre(previous[n]) - s * e;
        const bool valid = c.x >= level.margin && c.y >= level.margin &&
                           c.x < level.margin + level.valid_width &&
                           c.y < level.margin + level.valid_height;
        propagated[k] = valid ? level.index(c) : -1;
        joined[k] = valid && limited ? over_cost(regions.size[static_cast<std::size_t>(n)]) : 0.0f;
      }
      const float kept = limited ? over_cost(regions.size[q]) : 0.0f;
      // Cost of a candidate that keeps or joins a verbatim region past the limit: that of the
      // largest such region (the cost grows with the size).
      const auto region_cost = [&](int i) {
        float cost = previous[q] == i ? kept : 0.0f;
        for (int k = 0; k < 4; ++k)
          if (propagated[k] == i) cost = std::max(cost, joined[k]);
        return cost;
      };
      // Every candidate is tried once, in this order: the first strictly lowest total
      // wins. The distances of candidates known in advance are computed together (they are
      // independent: no chain of dependent loads and branches through them).
      int tried[kMaxCandidates];
      float tried_extra[kMaxCandidates], tried_distance[kMaxCandidates];
      int tried_count = 0;
      const auto seen = [&](int i) {
        for (int t = 0; t < tried_count; ++t)
          if (tried[t] == i) return true;
        return false;
      };
      const auto add = [&](int i) {
        if (seen(i)) return;
        tried[tried_count] = i;
        tried_extra[tried_count] = pass.penalty[static_cast<std::size_t>(i)] + region_cost(i);
        tried_distance[tried_count] =
            distance(query, pass.image.pitch, level.rows(i), level.sample_pitch, edge, whole, tail);
        ++tried_count;
      };
      const auto decide = [&](int t) {
        const float extra = tried_extra[t], d = tried_distance[t];
        if (extra < best_total && d + extra < best_total) {
          best_total = d + extra;
          best_cost = d;
          best = tried[t];
        }
      };
      add(previous[q]);
      add(level.index(grid.coord[q]));
      for (const int i : propagated)
        if (i >= 0) add(i);
      std::uint64_t sample = 0;
      for (int k = 0; k < random_samples; ++k)
        add(pick(mix(controls.seed, controls.stream, q * 64 + sample++), centres));
      for (int t = 0; t < tried_count; ++t) decide(t);

      // Random search around the best, radius halving (PatchMatch): each step looks around
      // the best so far. Computed ahead as if the best stayed what it is now (it mostly
      // does); from a step that changes it on, the steps are redone around the new best.
      glm::ivec2 offset[kMaxSteps];
      for (int k = 0; k < steps; ++k) {
        const int radius = radii[k];
        const std::uint64_t h = mix(controls.seed, controls.stream, q * 64 + sample++);
        offset[k] = {pick(h, 2 * radius + 1) - radius, pick(h >> 20, 2 * radius + 1) - radius};
      }
      const int guess = best;
      const int ahead = tried_count;
      for (int k = 0; k < steps; ++k) add(level.index(level.centre(guess) + offset[k]));
      int next_ahead = ahead;
      const int ahead_end = tried_count;
      tried_count = ahead;
      for (int k = 0; k < steps; ++k) {
        const int i = level.index(level.centre(best) + offset[k]);
        if (best == guess) {
          // As computed ahead: i is tried[next_ahead] unless it was seen before.
          if (next_ahead < ahead_end && tried[next_ahead] == i) {
            tried_count = ++next_ahead;
            decide(tried_count - 1);
          }
        } else if (!seen(i)) {
          add(i);
          decide(tried_count - 1);
        }
      }
      pass.next[q] = best;
      pass.next_cost[q] = best_cost;
    }
  }
}

/// Built for AVX2 and for the base instruction set (chosen at run time); both do the same
/// IEEE operations in the same order.
__attribute__((target_clones("avx2", "default"), flatten)) void search_rows(const Pass& pass,
                                                                            int begin, int end) {
  if (pass.level.radius == 3) {
    search_rows_of<7>(pass, begin, end);
  } else {
    search_rows_of<0>(pass, begin, end);
  }
}

}  // namespace

void search_pass(const StackLevel& level, LevelGrid& grid, const SearchControls& controls,
                 SearchBuffers& buffers) {
  // Usage count of every exemplar neighbourhood by the previous pass.
  std::vector<float>& penalty = buffers.penalty;
  penalty.assign(level.centre_count(), 0.0f);
  for (int i : grid.nearest) penalty[static_cast<std::size_t>(i)] += 1.0f;
  const float expected = static_cast<float>(grid.size()) / static_cast<float>(level.centre_count());
  // A neighbourhood used twice as often as the average costs a tenth of the exemplar's
  // neighbourhood spread times the weight.
  const float scale = static_cast<float>(0.1 * controls.occurrence_weight) * level.spread;
  for (float& p : penalty) {
    const float over = p / expected - 1.0f;
    p = over > 0.0f ? scale * over : 0.0f;
  }
  CopyRegions& regions = buffers.regions;
  if (controls.max_copy_area > 0.0) {
    copy_regions(level, grid, regions);
  } else {
    regions.region.clear();
    regions.size.clear();
  }
  const Mosaic image = mosaic(level, grid, buffers.mosaic);
  buffers.nearest.resize(grid.size());
  buffers.cost.resize(grid.size());
  const Pass pass{level,
                  grid,
                  controls,
                  image,
                  penalty,
                  regions,
                  static_cast<float>(controls.copy_weight) * level.spread,
                  static_cast<float>(controls.max_copy_area),
                  buffers.nearest,
                  buffers.cost};
  tbb::parallel_for(
      tbb::blocked_range<int>(0, grid.height),
      [&](const tbb::blocked_range<int>& rows) { search_rows(pass, rows.begin(), rows.end()); });
  grid.nearest.swap(buffers.nearest);
  grid.cost.swap(buffers.cost);
}

}  // namespace texgen::synthesis::plane
