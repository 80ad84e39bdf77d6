#pragma once
// Placing chart footprints into the map: a bottom-left bit-mask packer. The map keeps the
// footprints of placed charts grown by the padding; each new chart goes to the lowest then
// leftmost position where its own footprint touches none of them, holes between earlier
// charts included, in the orientation whose position has the least 16 * bottom + height.

#include <cstddef>
#include <functional>
#include <vector>

#include "atlas/bitmask.hpp"
#include "atlas/footprint.hpp"

namespace texgen::surfaces::detail {

/// A footprint in one orientation, as the placement uses it.
struct TurnedFootprint {
  BitMask mask;                 ///< touched texels
  BitMask grown;                ///< mask dilated by the padding, origin at (-padding, -padding)
  std::vector<int> run;         ///< per row: longest run of touched texels
  std::vector<int> first;       ///< per row: first touched column (width if none)
  std::vector<char> solid;      ///< per row: touched texels form one run
  std::vector<int> word_begin;  ///< per row: words [word_begin, word_end) hold its texels
  std::vector<int> word_end;
  std::vector<int> test_order;  ///< rows in the order collisions are looked for
  int key_row = 0;              ///< the row with the longest run
  int key_begin = 0;            ///< that run: columns [key_begin, key_end)
  int key_end = 0;
};
/// A chart's footprints in every orientation tried: 4 quarter turns per rotation angle,
/// orientation o = 4 * angle + turn.
using ChartTurns = std::vector<TurnedFootprint>;

/// Appends the four quarter turns (as BitMask::turned()) of `footprint` to `turns`.
void add_chart_turns(const Footprint& footprint, int padding, ChartTurns& turns);

/// Where the footprint's point (x, y) (continuous texel coordinates) lands after `turn`
/// quarter turns of a width x height footprint (as BitMask::turned()), before the offset.
struct TexelPoint {
  double x, y;
};
TexelPoint turn_texel(double x, double y, int turn, int width, int height);

struct Placement {
  int turn = 0;  ///< orientation: 4 * rotation angle index + quarter turns counter-clockwise
  int x = 0;     ///< offset of the turned footprint's column 0, texels
  int y = 0;     ///< offset of the turned footprint's row 0, texels
};

/// The turned footprints of the chart at position `rank` of the placement order, made on
/// demand (an attempt that fails early rasterises few charts).
using ChartTurnsOfRank = std::function<const ChartTurns&(std::size_t rank)>;

/// Places the charts in `order` into a map_size^2 map with `padding` empty texels between
/// charts and to the border. Returns false as soon as one does not fit.
bool place_charts(const ChartTurnsOfRank& turns_of, const std::vector<std::size_t>& order,
                  int map_size, int padding, std::vector<Placement>& placements);

}  // namespace texgen::surfaces::detail
