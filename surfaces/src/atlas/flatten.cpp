#include "atlas/flatten.hpp"

#include <utility>

#include <tbb/parallel_for.h>

#include "atlas/lscm.hpp"
#include "atlas/metrics.hpp"
#include "atlas/overlap.hpp"

namespace texgen::surfaces::detail {

bool flatten_chart(const AtlasFaces& table, ChartLayout& layout, double max_stretch) {
  if (layout.faces.size() == 1) {
    flatten_single_face(table, layout);
    normalize_chart(table, layout);
    return true;  // one triangle laid out as itself (or made up) is always valid
  }
  if (!flatten_lscm(table, layout)) return false;
  normalize_chart(table, layout);
  const ChartQuality quality = measure_chart(table, layout);
  return quality.finite && quality.flipped == 0 && quality.stretch.l2_stretch() <= max_stretch &&
         !chart_boundary_crosses_itself(layout);
}

std::vector<ChartLayout> flatten_all(const AtlasFaces& table, std::vector<ChartFaces> pending,
                                     double max_stretch, std::size_t& splits,
                                     core::Progress& progress) {
  std::vector<ChartLayout> done;
  while (!pending.empty()) {
    std::vector<ChartLayout> layouts(pending.size());
    std::vector<char> valid(pending.size(), 0);
    tbb::parallel_for(std::size_t{0}, pending.size(), [&](std::size_t i) {
      layouts[i] = make_chart_layout(table, pending[i]);
      valid[i] = flatten_chart(table, layouts[i], max_stretch) ? 1 : 0;
    });
    std::vector<ChartFaces> next;
    for (std::size_t i = 0; i < pending.size(); ++i) {
      if (valid[i]) {
        progress.advance(pending[i].size());
        done.push_back(std::move(layouts[i]));
        continue;
      }
      ++splits;
      for (ChartFaces& part : split_chart(table, pending[i])) next.push_back(std::move(part));
    }
    pending = std::move(next);
  }
  return done;
}

}  // namespace texgen::surfaces::detail
