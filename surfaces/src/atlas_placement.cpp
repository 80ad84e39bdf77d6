#include "atlas_placement.hpp"

#include <algorithm>
#include <bit>
#include <limits>

namespace texgen::surfaces::detail {

namespace {

TurnedFootprint make_turn(BitMask mask, int padding) {
  TurnedFootprint t;
  t.grown = mask.dilated(padding);
  const auto rows = static_cast<std::size_t>(mask.height());
  t.run.assign(rows, 0);
  t.first.assign(rows, mask.width());
  t.solid.assign(rows, 0);
  int best = -1;
  for (int r = 0; r < mask.height(); ++r) {
    // Runs of touched texels, walked set bit by set bit.
    int longest = 0, longest_end = 0, count = 0, run_end = -2, run_length = 0;
    const std::uint64_t* bits = mask.row(r);
    for (int k = 0; k < mask.words_per_row(); ++k) {
      for (std::uint64_t word = bits[k]; word != 0; word &= word - 1) {
        const int c = 64 * k + std::countr_zero(word);
        if (count++ == 0) t.first[static_cast<std::size_t>(r)] = c;
        run_length = c == run_end ? run_length + 1 : 1;
        run_end = c + 1;
        if (run_length > longest) {
          longest = run_length;
          longest_end = run_end;
        }
      }
    }
    t.run[static_cast<std::size_t>(r)] = longest;
    t.solid[static_cast<std::size_t>(r)] = count == longest ? 1 : 0;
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

// 0 when the footprint fits at (x, y); otherwise how far right the next position that can
// fit is at least (1 unless a solid row tells more).
int collision_skip(const BitMask& map, const TurnedFootprint& t, int x, int y) {
  const BitMask& m = t.mask;
  auto row_skip = [&](int r) {
    const std::uint64_t* bits = m.row(r);
    for (int k = 0; k < m.words_per_row(); ++k) {
      if (bits[k] == 0) continue;
      const std::uint64_t hit = map.bits_at(x + 64 * k, y + r) & bits[k];
      if (hit == 0) continue;
      const auto ri = static_cast<std::size_t>(r);
      if (!t.solid[ri]) return 1;
      // A solid row covers the map texel at its first hit j for every shift up to j - first.
      const int j = 64 * k + std::countr_zero(hit);
      return std::max(1, j - t.first[ri] + 1);
    }
    return 0;
  };
  for (const int r : t.test_order) {
    if (const int skip = row_skip(r)) return skip;
  }
  return 0;
}

}  // namespace

ChartTurns make_chart_turns(const Footprint& footprint, int padding) {
  return {make_turn(footprint.mask, padding), make_turn(footprint.mask.turned(1), padding),
          make_turn(footprint.mask.turned(2), padding),
          make_turn(footprint.mask.turned(3), padding)};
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

bool place_charts(const std::vector<ChartTurns>& charts, const std::vector<std::size_t>& order,
                  int map_size, int padding, std::vector<Placement>& placements) {
  BitMask map(map_size, map_size);
  for (int y = 0; y < map_size; ++y) {
    for (int x = 0; x < map_size; ++x) {
      if (x < padding || y < padding || x >= map_size - padding || y >= map_size - padding) {
        map.set(x, y);
      }
    }
  }
  std::vector<int> clear_run(static_cast<std::size_t>(map_size));
  for (int y = 0; y < map_size; ++y)
    clear_run[static_cast<std::size_t>(y)] = longest_clear_run(map, y);
  int first_open = padding;
  placements.assign(charts.size(), Placement{});

  for (const std::size_t chart : order) {
    bool found = false;
    Placement best;
    int best_top = std::numeric_limits<int>::max();
    for (int turn = 0; turn < 4; ++turn) {
      const TurnedFootprint& t = charts[chart][static_cast<std::size_t>(turn)];
      const int w = t.mask.width();
      const int h = t.mask.height();
      const int key_length = t.key_end - t.key_begin;
      for (int y = first_open; y + h <= map_size; ++y) {
        if (y + h >= best_top) break;  // cannot beat the best turn so far
        bool possible = clear_run[static_cast<std::size_t>(y + t.key_row)] >= key_length;
        for (int r = 0; r < h && possible; ++r) {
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
        best_top = y + h;
        break;
      }
    }
    if (!found) return false;
    placements[chart] = best;
    const TurnedFootprint& t = charts[chart][static_cast<std::size_t>(best.turn)];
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
