#include "atlas/straighten.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <tuple>
#include <utility>

#include "atlas/local_index.hpp"

namespace texgen::surfaces::detail {

namespace {

constexpr int kPasses = 3;

// The chart the face (now in chart a) moves to, -1 when it stays; `owner_of(g)` is the chart
// of face g (-1: in no chart, or not looked at).
template <typename OwnerOf>
std::int32_t better_chart(const AtlasFace& face, std::int32_t a, OwnerOf&& owner_of) {
  std::array<std::int32_t, 3> owner{};
  int own = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const std::int32_t g = face.neighbour[k];
    owner[k] = g == kNoFace ? -1 : owner_of(static_cast<std::uint32_t>(g));
    own += owner[k] == a ? 1 : 0;
  }
  if (own > 1) return -1;
  // The other chart holding the longest part of the face's edges, and the seam the face has
  // now (edges to other charts) against the one it would have in that chart.
  std::int32_t best = -1;
  double best_length = 0.0;
  for (std::size_t k = 0; k < 3; ++k) {
    const std::int32_t b = owner[k];
    if (b < 0 || b == a) continue;
    double length = 0.0;
    for (std::size_t j = 0; j < 3; ++j) length += owner[j] == b ? face.edge_length[j] : 0.0;
    if (length > best_length) {
      best_length = length;
      best = b;
    }
  }
  if (best < 0) return -1;
  double seam_now = 0.0, seam_moved = 0.0;
  for (std::size_t k = 0; k < 3; ++k) {
    if (owner[k] < 0) continue;  // mesh border, no seam either way
    seam_now += owner[k] != a ? face.edge_length[k] : 0.0;
    seam_moved += owner[k] != best ? face.edge_length[k] : 0.0;
  }
  return seam_moved < 0.999 * seam_now ? best : -1;
}

// Moves faces over, for a few passes: `faces` (increasing) are looked at, chart_of[i] is the
// chart of faces[i] (-1: none) and `index_of(g)` the position of face g in `faces` (-1 when
// it is not there).
template <typename IndexOf>
void straighten(const AtlasFaces& table, const std::vector<std::uint32_t>& faces,
                std::vector<std::int32_t>& chart_of, IndexOf&& index_of) {
  auto owner_of = [&](std::uint32_t g) {
    const std::int32_t i = index_of(g);
    return i < 0 ? -1 : chart_of[static_cast<std::size_t>(i)];
  };
  bool moved = true;
  for (int pass = 0; pass < kPasses && moved; ++pass) {
    moved = false;
    for (std::size_t i = 0; i < faces.size(); ++i) {
      const std::int32_t a = chart_of[i];
      if (a < 0) continue;
      const std::int32_t b = better_chart(table.faces[faces[i]], a, owner_of);
      if (b < 0) continue;
      chart_of[i] = b;
      moved = true;
    }
  }
}

// The non-empty charts of the faces (in increasing order) after straightening.
std::vector<ChartFaces> regroup(const std::vector<std::uint32_t>& faces,
                                const std::vector<std::int32_t>& chart_of, std::size_t charts) {
  std::vector<ChartFaces> out(charts);
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (chart_of[i] >= 0) out[static_cast<std::size_t>(chart_of[i])].push_back(faces[i]);
  }
  std::erase_if(out, [](const ChartFaces& c) { return c.empty(); });
  return out;
}

}  // namespace

void straighten_boundaries(const AtlasFaces& table, std::vector<ChartFaces>& charts) {
  std::vector<std::uint32_t> faces(table.faces.size());
  std::iota(faces.begin(), faces.end(), std::uint32_t{0});
  std::vector<std::int32_t> chart_of(table.faces.size(), -1);
  for (std::size_t c = 0; c < charts.size(); ++c) {
    for (const std::uint32_t f : charts[c]) chart_of[f] = static_cast<std::int32_t>(c);
  }
  straighten(table, faces, chart_of, [](std::uint32_t g) { return static_cast<std::int32_t>(g); });
  charts = regroup(faces, chart_of, charts.size());
}

void straighten_parts(const AtlasFaces& table, std::vector<ChartFaces>& parts) {
  std::vector<std::pair<std::uint32_t, std::int32_t>> owned;  // (face, part)
  for (std::size_t p = 0; p < parts.size(); ++p) {
    for (const std::uint32_t f : parts[p]) owned.emplace_back(f, static_cast<std::int32_t>(p));
  }
  std::sort(owned.begin(), owned.end());
  std::vector<std::uint32_t> faces(owned.size());
  std::vector<std::int32_t> chart_of(owned.size());
  for (std::size_t i = 0; i < owned.size(); ++i) std::tie(faces[i], chart_of[i]) = owned[i];
  const LocalIndex index(table, faces);
  straighten(table, faces, chart_of, [&](std::uint32_t g) { return index[g]; });
  parts = regroup(faces, chart_of, parts.size());
}

}  // namespace texgen::surfaces::detail
