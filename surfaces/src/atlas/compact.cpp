#include "atlas/compact.hpp"

#include <utility>

#include <tbb/parallel_for.h>

#include "atlas/charts.hpp"
#include "atlas/flatten.hpp"
#include "atlas/orient.hpp"

namespace texgen::surfaces::detail {

namespace {

// Measured on the shared meshes (1024^2, 2 texels of padding): splitting the charts that fill
// less than 80 % of their least box whenever the parts' boxes are at most 5 % larger in all,
// and the charts holding more than 3 % of the mesh (few big charts leave gaps no later chart
// fills) whenever the parts' boxes are no larger, takes (with the packer's 8 orientations)
// the median packing from 0.671 to 0.736 and the median seam length from 10.2 to 13.4 (the
// knot: 22 -> 127 charts, its arcs cut into straighter pieces). Splitting big charts with 5 %
// growth too: more seams (median 15.3), no better packing.
constexpr double kMaxFill = 0.8;          // charts filling more of their least box are kept
constexpr double kMaxBoxGrowth = 1.05;    // their parts' boxes may be this much larger in all
constexpr double kBigShare = 0.03;        // charts holding more of the mesh's area are split
constexpr double kMaxBigBoxGrowth = 1.0;  // when their parts' boxes are no larger in all
constexpr double kMinShare = 0.005;       // charts holding less of the mesh's area are kept
constexpr std::size_t kMinFaces = 8;
constexpr int kRounds = 6;

double chart_area(const AtlasFaces& table, const ChartLayout& chart) {
  double area = 0.0;
  for (const std::uint32_t f : chart.faces) area += table.faces[f].area;
  return area;
}

// The parts of a chart worth splitting (empty: keep the chart as it is).
std::vector<ChartLayout> try_split(const AtlasFaces& table, const ChartLayout& chart,
                                   double total_area, double max_stretch) {
  if (chart.faces.size() < kMinFaces) return {};
  // After normalize_chart() the uvs are in object units: uv area = 3D area.
  const double area = chart_area(table, chart);
  const double box = minimal_box_area(chart.uv);
  const bool big = area > kBigShare * total_area;
  if (!big && (area < kMinShare * total_area || !(box > 0.0) || area / box > kMaxFill)) return {};
  std::vector<ChartLayout> parts;
  double boxes = 0.0;
  for (ChartFaces& faces : split_chart(table, chart.faces)) {
    ChartLayout part = make_chart_layout(table, faces);
    if (!flatten_chart(table, part, max_stretch)) return {};
    boxes += minimal_box_area(part.uv);
    parts.push_back(std::move(part));
  }
  if (parts.size() < 2 || !(boxes < (big ? kMaxBigBoxGrowth : kMaxBoxGrowth) * box)) return {};
  return parts;
}

}  // namespace

std::vector<ChartLayout> split_sprawling_charts(const AtlasFaces& table,
                                                std::vector<ChartLayout> charts, double max_stretch,
                                                std::size_t& splits) {
  double total_area = 0.0;
  for (const ChartLayout& c : charts) total_area += chart_area(table, c);
  std::vector<ChartLayout> done;
  for (int round = 0; round < kRounds && !charts.empty(); ++round) {
    std::vector<std::vector<ChartLayout>> parts(charts.size());
    tbb::parallel_for(std::size_t{0}, charts.size(), [&](std::size_t i) {
      parts[i] = try_split(table, charts[i], total_area, max_stretch);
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
