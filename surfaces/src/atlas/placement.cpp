#include "atlas/placement.hpp"

#include <algorithm>
#include <bit>
#include <limits>
#include <utility>

namespace texgen::surfaces::detail {

namespace {

TurnedFootprint make_turn(BitMask mask, BitMask grown) {
  TurnedFootprint t;
  t.grown = std::move(grown);
  const auto rows = static_cast<std::size_t>(mask.height());
  t.run.assign(rows, 0);
  t.first.assign(rows, mask.width());
  t.solid.assign(rows, 0);
  t.word_begin.assign(rows, 0);
  t.word_end.assign(rows, 0);
  int best = -1;
  for (int r = 0; r < mask.height(); ++r) {
    const auto ri = static_cast<std::size_t>(r);
    int longest = 0, longest_end = 0, count = 0, first = -1, last = -1;
    mask.for_each_set_run(r, [&](int begin, int end) {
      if (first < 0) first = begin;
      last = end - 1;
      count += end - begin;
      if (end - begin > longest) {  // the first of the longest runs
        longest = end - begin;
        longest_end = end;
      }
    });
    if (first >= 0) {
      t.first[ri] = first;
      t.word_begin[ri] = first >> 6;
      t.word_end[ri] = (last >> 6) + 1;
    }
    t.run[ri] = longest;
    t.solid[ri] = count == longest ? 1 : 0;
    if (longest > best) {
      best = longest;
      t.key_row = r;
      t.key_begin = longest_end - longest;
      t.key_end = longest_end;
    }
  }
  // Key row, then the rows spread out (ends, middle, quarters, ...): a collision anywhere is
  // found after few rows.
  t.test_order.push_back(t.key_row);
  std::vector<char> queued(rows, 0);
  queued[static_cast<std::size_t>(t.key_row)] = 1;
  std::vector<std::pair<int, int>> spans{{0, mask.height() - 1}};
  for (std::size_t i = 0; i < spans.size(); ++i) {
    const auto [lo, hi] = spans[i];
    if (lo > hi) continue;
    for (const int r : {lo, hi, (lo + hi) / 2}) {
      if (!queued[static_cast<std::size_t>(r)]) {
        queued[static_cast<std::size_t>(r)] = 1;
        t.test_order.push_back(r);
      }
    }
    const int mid = (lo + hi) / 2;
    spans.emplace_back(lo + 1, mid - 1);
    spans.emplace_back(mid + 1, hi - 1);
  }
  t.mask = std::move(mask);
  return t;
}

// Longest clear run of every row of the map.
int longest_clear_run(const BitMask& map, int y) {
  int longest = 0;
  map.for_each_clear_run(y, [&](int begin, int end) { longest = std::max(longest, end - begin); });
  return longest;
}

// Columns [begin, end) of the run of set bits that holds the set bit j of row r of `mask`.
std::pair<int, int> run_around(const BitMask& mask, int r, int j) {
  const std::uint64_t* bits = mask.row(r);
  int k = j >> 6;
  const int b = j & 63;
  int ones = std::countl_one(bits[k] << (63 - b));  // bits b, b - 1, ... of word k
  int begin = j - ones + 1;
  bool reaches_word_start = ones == b + 1;
  while (reaches_word_start && k > 0) {
    --k;
    ones = std::countl_one(bits[k]);
    begin -= ones;
    reaches_word_start = ones == 64;
  }
  int end = j;
  while (true) {  // bits past the last word read as clear
    ones = std::countr_one(mask.bits_at(end, r));
    end += ones;
    if (ones < 64) break;
  }
  return {begin, end};
}

// 0 when the footprint fits at (x, y); otherwise how far right the next position that can
// fit is at least. When mask texel j of row r hits the map, the run of the mask row around j
// needs a clear run of the map row at least as long, right of the hit texel.
int collision_skip(const BitMask& map, const TurnedFootprint& t, int x, int y) {
  const BitMask& m = t.mask;
  auto row_skip = [&](int r) {
    const std::uint64_t* bits = m.row(r);
    const auto ri = static_cast<std::size_t>(r);
    for (int k = t.word_begin[ri]; k < t.word_end[ri]; ++k) {
      if (bits[k] == 0) continue;
      const std::uint64_t hit = map.bits_at(x + 64 * k, y + r) & bits[k];
      if (hit == 0) continue;
      const int j = 64 * k + std::countr_zero(hit);
      const auto [begin, end] =
          t.solid[ri] ? std::pair{t.first[ri], t.first[ri] + t.run[ri]} : run_around(m, r, j);
      const int clear = map.find_clear_run(y + r, x + j + 1, end - begin);
      return clear - begin - x;  // > 0: clear > x + j >= x + begin
    }
    return 0;
  };
  for (const int r : t.test_order) {
    if (const int skip = row_skip(r)) return skip;
  }
  return 0;
}

// Which orientation wins: the one placed lowest, its height breaking near ties. Measured on
// the shared meshes at 1024^2 against the lowest top alone: median packing 0.656 -> 0.671 with
// 4 y + h; with two rotation angles and the sprawling charts split, 16 y + h: 0.727 -> 0.736.
int placement_cost(int y, int height) {
  return 16 * y + height;
}

}  // namespace

void add_chart_turns(const Footprint& footprint, int padding, ChartTurns& turns) {
  // The quarter turns of BitMask::turned(), from the mask and its transpose; the padding grows
  // the same way in every direction, so the grown masks turn with them.
  const BitMask grown = footprint.mask.dilated(padding);
  const BitMask grown_columns = grown.transposed();
  turns.push_back(make_turn(footprint.mask, grown));
  turns.push_back(
      make_turn(footprint.columns.mirrored_columns(), grown_columns.mirrored_columns()));
  turns.push_back(make_turn(footprint.mask.mirrored_columns().mirrored_rows(),
                            grown.mirrored_columns().mirrored_rows()));
  turns.push_back(make_turn(footprint.columns.mirrored_rows(), grown_columns.mirrored_rows()));
}

TexelPoint turn_texel(double x, double y, int turn, int width, int height) {
  switch (turn) {
    case 1:
      return {static_cast<double>(height) - y, x};
    case 2:
      return {static_cast<double>(width) - x, static_cast<double>(height) - y};
    case 3:
      return {y, static_cast<double>(width) - x};
    default:
      return {x, y};
  }
}

bool place_charts(const ChartTurnsOfRank& turns_of, const std::vector<std::size_t>& order,
                  int map_size, int padding, std::vector<Placement>& placements) {
  BitMask map(map_size, map_size);
  for (int y = 0; y < map_size; ++y) {
    if (y < padding || y >= map_size - padding) {
      map.set_span(y, 0, map_size);
    } else {
      map.set_span(y, 0, padding);
      map.set_span(y, map_size - padding, map_size);
    }
  }
  std::vector<int> clear_run(static_cast<std::size_t>(map_size));
  for (int y = 0; y < map_size; ++y)
    clear_run[static_cast<std::size_t>(y)] = longest_clear_run(map, y);
  int first_open = padding;
  placements.assign(order.size(), Placement{});

  for (std::size_t rank = 0; rank < order.size(); ++rank) {
    const std::size_t chart = order[rank];
    const ChartTurns& turns = turns_of(rank);
    bool found = false;
    Placement best;
    int best_cost = std::numeric_limits<int>::max();
    for (int turn = 0; turn < static_cast<int>(turns.size()); ++turn) {
      const TurnedFootprint& t = turns[static_cast<std::size_t>(turn)];
      const int w = t.mask.width();
      const int h = t.mask.height();
      const int key_length = t.key_end - t.key_begin;
      for (int y = first_open; y + h <= map_size; ++y) {
        if (placement_cost(y, h) >= best_cost) break;  // cannot beat the best turn so far
        bool possible = clear_run[static_cast<std::size_t>(y + t.key_row)] >= key_length;
        // Rows spread out first: where the map is too narrow, it usually is over several rows.
        for (std::size_t i = 1; i < t.test_order.size() && possible; ++i) {
          const int r = t.test_order[i];
          possible =
              clear_run[static_cast<std::size_t>(y + r)] >= t.run[static_cast<std::size_t>(r)];
        }
        if (!possible) continue;
        int hit = -1;
        map.for_each_clear_run(y + t.key_row, [&](int begin, int end) {
          if (hit >= 0 || end - begin < key_length) return;
          for (int x = std::max(0, begin - t.key_begin);
               x <= end - t.key_end && x + w <= map_size;) {
            const int skip = collision_skip(map, t, x, y);
            if (skip == 0) {
              hit = x;
              return;
            }
            x += skip;
          }
        });
        if (hit < 0) continue;
        found = true;
        best = {turn, hit, y};
        best_cost = placement_cost(y, h);
        break;
      }
    }
    if (!found) return false;
    placements[chart] = best;
    const TurnedFootprint& t = turns[static_cast<std::size_t>(best.turn)];
    map.add(t.grown, best.x - padding, best.y - padding);
    const int low = std::max(0, best.y - padding);
    const int high = std::min(map_size, best.y + t.mask.height() + padding);
    for (int y = low; y < high; ++y)
      clear_run[static_cast<std::size_t>(y)] = longest_clear_run(map, y);
    while (first_open < map_size && clear_run[static_cast<std::size_t>(first_open)] == 0)
      ++first_open;
  }
  return true;
}

}  // namespace texgen::surfaces::detail
