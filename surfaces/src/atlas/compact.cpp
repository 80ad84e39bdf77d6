#include "atlas/compact.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <tbb/parallel_for.h>

#include "atlas/charts.hpp"
#include "atlas/flatten.hpp"
#include "atlas/local_index.hpp"
#include "atlas/orient.hpp"
#include "atlas/straighten.hpp"

namespace texgen::surfaces::detail {

namespace {

// Measured on the shared meshes (1024^2, 2 texels of padding): splitting the charts that fill
// less than 80 % of their least box whenever the parts' boxes are at most 5 % larger in all,
// and the charts holding more than 3 % of the mesh (few big charts leave gaps no later chart
// fills) whenever the parts' boxes are no larger, takes (with the packer's 8 orientations)
// the median packing from 0.671 to 0.736 and the median seam length from 10.2 to 13.4 (the
// knot: 22 -> 127 charts, its arcs cut into straighter pieces). Splitting big charts with 5 %
// growth too: more seams (median 15.3), no better packing.
// Straightening the cut between the parts (its teeth made the parts' boxes larger, so fewer
// splits paid) and splitting charts down to 0.3 % of the mesh's area instead of 0.5 % (more
// small charts, which fill the gaps between the big ones) take the median packing from 0.738
// to 0.768 (knot 0.682 -> 0.719; elephant-with-holes, its charts full of the mesh's holes,
// 0.654 -> 0.690) and the median seam length from 13.4 to 14.7. Splitting down to 0.15 %
// brings elephant-with-holes to 0.719 (every shared mesh >= 0.7, median seam 15.7); it packs
// the gaps so full that a MIP level 2 lookup at a chart edge reaches gutter texels 3-4 texels
// out, which a 2-texel evaluated border left to push-pull (seam error 2.85-3.0 times the
// interior's on blobby, cow and elephant, limit 2.75): the bake now evaluates 4 texels
// (AtlasBakeOptions::edge_dilation), and every shared mesh passes.
constexpr double kMaxFill = 0.8;          // charts filling more of their least box are kept
constexpr double kMaxBoxGrowth = 1.05;    // their parts' boxes may be this much larger in all
constexpr double kBigShare = 0.03;        // charts holding more of the mesh's area are split
constexpr double kMaxBigBoxGrowth = 1.0;  // when their parts' boxes are no larger in all
constexpr double kMinShare = 0.0015;      // charts holding less of the mesh's area are kept
// Nor are charts under this many paddings squared at the expected density: at small maps
// (the built-in torus at 32^2 with 4 texels: 32 charts that no longer fit) the parts' own
// padding rings cost more than their boxes save.
constexpr double kMinSidePaddings = 8.0;
// The expected density when the map sets it: the packing reached on the shared meshes.
constexpr double kExpectedPacking = 0.7;
constexpr std::size_t kMinFaces = 8;
constexpr int kRounds = 6;
// Flattened anew, the parts' boxes came out at 0.95-1.19 times those of the chart's own layout
// of them (median 1.0; bunny, 2048^2): splits whose parts already take more than this times
// the allowed box area in that layout are refused without flattening them.
constexpr double kPredictionSlack = 1.08;

double chart_area(const AtlasFaces& table, const ChartLayout& chart) {
  double area = 0.0;
  for (const std::uint32_t f : chart.faces) area += table.faces[f].area;
  return area;
}

// The least-area boxes of the parts `cut` of `chart` as the chart lays them out, summed.
double parts_box_area(const AtlasFaces& table, const ChartLayout& chart,
                      const std::vector<ChartFaces>& cut) {
  const LocalIndex index(table, chart.faces);
  double boxes = 0.0;
  std::vector<glm::dvec2> uv;
  for (const ChartFaces& part : cut) {
    uv.clear();
    for (const std::uint32_t f : part) {
      for (const std::uint32_t v : chart.corners[static_cast<std::size_t>(index[f])]) {
        uv.push_back(chart.uv[v]);
      }
    }
    boxes += minimal_box_area(uv);
  }
  return boxes;
}

// The parts of a chart worth splitting (empty: keep the chart as it is).
std::vector<ChartLayout> try_split(const AtlasFaces& table, const ChartLayout& chart,
                                   double total_area, double min_area, double max_stretch) {
  if (chart.faces.size() < kMinFaces) return {};
  // After normalize_chart() the uvs are in object units: uv area = 3D area.
  const double area = chart_area(table, chart);
  const double box = minimal_box_area(chart.uv);
  const bool big = area > kBigShare * total_area;
  if (!big && (area < min_area || !(box > 0.0) || area / box > kMaxFill)) return {};
  std::vector<ChartLayout> parts;
  double boxes = 0.0;
  std::vector<ChartFaces> cut = split_chart(table, chart.faces);
  straighten_parts(table, cut);
  // Most splits that would not pay are seen from the chart's own layout, before flattening.
  const double limit = (big ? kMaxBigBoxGrowth : kMaxBoxGrowth) * box;
  if (!(parts_box_area(table, chart, cut) < kPredictionSlack * limit)) return {};
  for (ChartFaces& faces : cut) {
    ChartLayout part = make_chart_layout(table, faces);
    if (!flatten_chart(table, part, max_stretch)) return {};
    boxes += minimal_box_area(part.uv);
    parts.push_back(std::move(part));
  }
  if (parts.size() < 2 || !(boxes < limit)) return {};
  return parts;
}

}  // namespace

std::vector<ChartLayout> split_sprawling_charts(const AtlasFaces& table,
                                                std::vector<ChartLayout> charts, double max_stretch,
                                                const SplitScale& scale, std::size_t& splits) {
  double total_area = 0.0;
  for (const ChartLayout& c : charts) total_area += chart_area(table, c);
  const double side = static_cast<double>(scale.map_size);
  const double density = scale.texels_per_unit > 0.0
                             ? scale.texels_per_unit
                             : std::sqrt(kExpectedPacking * side * side / total_area);
  const double min_side = kMinSidePaddings * scale.padding_texels / density;
  const double min_area = std::max(kMinShare * total_area, min_side * min_side);
  std::vector<ChartLayout> done;
  for (int round = 0; round < kRounds && !charts.empty(); ++round) {
    std::vector<std::vector<ChartLayout>> parts(charts.size());
    tbb::parallel_for(std::size_t{0}, charts.size(), [&](std::size_t i) {
      parts[i] = try_split(table, charts[i], total_area, min_area, max_stretch);
    });
    std::vector<ChartLayout> next;  // parts are tried again next round
    for (std::size_t i = 0; i < charts.size(); ++i) {
      if (parts[i].empty()) {
        done.push_back(std::move(charts[i]));
        continue;
      }
      ++splits;
      for (ChartLayout& part : parts[i]) next.push_back(std::move(part));
    }
    charts = std::move(next);
  }
  for (ChartLayout& c : charts) done.push_back(std::move(c));
  return done;
}

}  // namespace texgen::surfaces::detail
