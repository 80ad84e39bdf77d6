#include "vote.hpp"

#include <cstring>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "quality/float4.hpp"

namespace texgen::synthesis::plane {
namespace {

/// Most votes per texel (edge 15), rounded up to whole Float8s.
constexpr int kMaxVotes = (15 * 15 + 7) / 8 * 8;

/// What one vote reads, and where it writes.
struct Vote {
  const StackLevel& level;
  const LevelGrid& grid;
  /// Exemplar texel index (y * width + x) of every nearest centre, padded by the radius on
  /// every side.
  const std::vector<int>& centre;
  int padded_width = 0;
  std::vector<glm::ivec2>& next;
};

/// Votes rows [begin, end) for neighbourhoods of edge kEdge (0: any, read from the level).
template <int kEdge>
[[gnu::always_inline]] inline void vote_rows_of(const Vote& vote, int begin, int end) {
  const StackLevel& level = vote.level;
  const int edge = kEdge > 0 ? kEdge : 2 * level.radius + 1, r = edge / 2, s = level.spacing;
  const int count = edge * edge, vectors = (count + 7) / 8;
  // Vote (dx, dy) comes from the neighbourhood centred at (x - dx, y - dy), which covers
  // this texel at offset (dx, dy): the texel index of that centre plus s (dy width + dx).
  int votes[kMaxVotes];
  // The votes' colours, one array per channel, eight votes per Float8 below; the spare votes
  // past `count` are black, and kept out of the least distance by `spare`.
  alignas(32) float red[kMaxVotes] = {}, green[kMaxVotes] = {}, blue[kMaxVotes] = {};
  detail::Int8 spare{};
  for (int k = count - 8 * (vectors - 1); k < 8; ++k) spare[k] = -1;
  const detail::Float8 far = std::numeric_limits<float>::max() - detail::Float8{};
  const float n = static_cast<float>(count);
  // Sum of the lanes: halves, then (0 + 1) + (2 + 3).
  const auto lane_sum = [](const detail::Float8& v) {
    return detail::horizontal_sum(__builtin_shufflevector(v, v, 0, 1, 2, 3) +
                                  __builtin_shufflevector(v, v, 4, 5, 6, 7));
  };
  for (int y = begin; y < end; ++y) {
    for (int x = 0; x < vote.grid.width; ++x) {
      const int* centre =
          &vote.centre[static_cast<std::size_t>(y) * static_cast<std::size_t>(vote.padded_width) +
                       static_cast<std::size_t>(x)];
      for (int dy = -r, i = 0; dy <= r; ++dy) {
        const int* row = centre + (r - dy) * vote.padded_width + r;
        const int step = s * dy * level.width;
        for (int dx = -r; dx <= r; ++dx, ++i) {
          const int v = row[-dx] + step + s * dx;
          votes[i] = v;
          const float* rgb = &level.color4[static_cast<std::size_t>(v) * 4];
          red[i] = rgb[0];
          green[i] = rgb[1];
          blue[i] = rgb[2];
        }
      }
      // The mean colour: per channel, the Float8s summed in order, then their lanes.
      detail::Float8 sr{}, sg{}, sb{}, cr, cg, cb;
      for (int k = 0; k < vectors; ++k) {
        detail::load8(cr, red + 8 * k);
        detail::load8(cg, green + 8 * k);
        detail::load8(cb, blue + 8 * k);
        sr += cr;
        sg += cg;
        sb += cb;
      }
      const detail::Float8 mr = lane_sum(sr) / n - detail::Float8{},
                           mg = lane_sum(sg) / n - detail::Float8{},
                           mb = lane_sum(sb) / n - detail::Float8{};
      // The first vote whose colour is closest to the mean: the distances eight at a time,
      // their least, then the first vote at it.
      alignas(32) float distance[kMaxVotes];
      detail::Float8 least = far;
      for (int k = 0; k < vectors; ++k) {
        detail::load8(cr, red + 8 * k);
        detail::load8(cg, green + 8 * k);
        detail::load8(cb, blue + 8 * k);
        const detail::Float8 dr = cr - mr, dg = cg - mg, db = cb - mb;
        detail::Float8 d = (dr * dr + dg * dg) + db * db;
        if (k == vectors - 1) d = spare ? far : d;
        std::memcpy(distance + 8 * k, &d, sizeof d);
        least = d < least ? d : least;
      }
      float lowest = least[0];
      for (int k = 1; k < 8; ++k) lowest = least[k] < lowest ? least[k] : lowest;
      int chosen = 0;
      while (distance[chosen] != lowest) ++chosen;
      vote.next[vote.grid.at(x, y)] = {votes[chosen] % level.width, votes[chosen] / level.width};
    }
  }
}

/// Built for AVX2 and for the base instruction set (chosen at run time); both do the same
/// IEEE operations in the same order.
__attribute__((target_clones("avx2", "default"), flatten)) void vote_rows(const Vote& vote,
                                                                          int begin, int end) {
  if (vote.level.radius == 3) {
    vote_rows_of<7>(vote, begin, end);
  } else {
    vote_rows_of<0>(vote, begin, end);
  }
}

}  // namespace

void vote_pass(const StackLevel& level, LevelGrid& grid, VoteBuffers& buffers) {
  const int r = level.radius;
  // The centres of the nearest neighbourhoods, with r positions of periodic border on every
  // side (no wrap in the loop below).
  const int padded_width = grid.width + 2 * r, padded_height = grid.height + 2 * r;
  std::vector<int>& centre = buffers.centres;
  centre.resize(static_cast<std::size_t>(padded_width) * static_cast<std::size_t>(padded_height));
  const auto texel_index = [&](int i) {
    const glm::ivec2 c = level.centre(i);
    return c.y * level.width + c.x;
  };
  tbb::parallel_for(
      tbb::blocked_range<int>(0, padded_height), [&](const tbb::blocked_range<int>& rows) {
        for (int y = rows.begin(); y < rows.end(); ++y)
          for (int x = 0; x < padded_width; ++x)
            centre[static_cast<std::size_t>(y) * static_cast<std::size_t>(padded_width) +
                   static_cast<std::size_t>(x)] = texel_index(grid.nearest[grid.at(x - r, y - r)]);
      });
  buffers.coord.resize(grid.size());
  const Vote vote{level, grid, centre, padded_width, buffers.coord};
  tbb::parallel_for(
      tbb::blocked_range<int>(0, grid.height),
      [&](const tbb::blocked_range<int>& rows) { vote_rows(vote, rows.begin(), rows.end()); });
  grid.coord.swap(buffers.coord);
}

}  // namespace texgen::synthesis::plane
