#include "copy_regions.hpp"

#include <algorithm>
#include <numeric>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace texgen::synthesis::plane {
namespace {

int find(std::vector<int>& parent, int x) {
  while (parent[static_cast<std::size_t>(x)] != x) {
    parent[static_cast<std::size_t>(x)] =
        parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    x = parent[static_cast<std::size_t>(x)];
  }
  return x;
}

}  // namespace

void copy_regions(const StackLevel& level, const LevelGrid& grid, CopyRegions& out) {
  // Union-find, the lower index the root (so a region's root is its lowest index whatever
  // the order of the joins): bands of rows in parallel, each touching its own positions only,
  // then the joins across bands, then every position's root.
  std::vector<int>& parent = out.parent;
  parent.resize(grid.size());
  const auto join = [&](int a, int b) {
    a = find(parent, a);
    b = find(parent, b);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  };
  const int s = level.spacing;
  // Whether the copy at q continues at the position `to` a step (s x, s y) away.
  const auto continues = [&](int q, int to, glm::ivec2 step) {
    return level.centre(grid.nearest[static_cast<std::size_t>(to)]) ==
           level.centre(grid.nearest[static_cast<std::size_t>(q)]) + step;
  };
  const auto down = [&](int x, int y) {
    const int q = static_cast<int>(grid.at(x, y)), below = static_cast<int>(grid.at(x, y + 1));
    if (continues(q, below, {0, s})) join(q, below);
  };
  constexpr int kBand = 32;
  const int bands = (grid.height + kBand - 1) / kBand;
  tbb::parallel_for(0, bands, [&](int band) {
    const int y0 = band * kBand, y1 = std::min(grid.height, y0 + kBand);
    std::iota(parent.begin() + static_cast<std::ptrdiff_t>(grid.at(0, y0)),
              parent.begin() + static_cast<std::ptrdiff_t>(grid.at(0, y1 - 1)) + grid.width,
              static_cast<int>(grid.at(0, y0)));
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < grid.width; ++x) {
        const int q = static_cast<int>(grid.at(x, y)), right = static_cast<int>(grid.at(x + 1, y));
        if (continues(q, right, {s, 0})) join(q, right);
        if (y + 1 < y1) down(x, y);
      }
  });
  for (int band = 0; band < bands; ++band)
    for (int x = 0; x < grid.width; ++x) down(x, std::min(grid.height, (band + 1) * kBand) - 1);
  out.region.resize(grid.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, grid.size()),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t q = range.begin(); q < range.end(); ++q) {
                        int root = static_cast<int>(q);
                        while (parent[static_cast<std::size_t>(root)] != root)
                          root = parent[static_cast<std::size_t>(root)];
                        out.region[q] = root;
                      }
                    });
  out.count.assign(grid.size(), 0);
  for (const int root : out.region) ++out.count[static_cast<std::size_t>(root)];
  out.size.resize(grid.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, grid.size()),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t q = range.begin(); q < range.end(); ++q)
                        out.size[q] = out.count[static_cast<std::size_t>(out.region[q])];
                    });
}

}  // namespace texgen::synthesis::plane
