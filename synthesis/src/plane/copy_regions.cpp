#include "copy_regions.hpp"

#include <algorithm>
#include <numeric>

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
  const int n = static_cast<int>(grid.size());
  // Union-find in out.region: parent links, the lower index the root.
  std::vector<int>& parent = out.region;
  parent.resize(grid.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto join = [&](int a, int b) {
    a = find(parent, a);
    b = find(parent, b);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  };
  const int s = level.spacing;
  for (int y = 0; y < grid.height; ++y)
    for (int x = 0; x < grid.width; ++x) {
      const int q = static_cast<int>(grid.at(x, y));
      const glm::ivec2 c = level.centre(grid.nearest[static_cast<std::size_t>(q)]);
      const int right = static_cast<int>(grid.at(x + 1, y)),
                down = static_cast<int>(grid.at(x, y + 1));
      if (level.centre(grid.nearest[static_cast<std::size_t>(right)]) == c + glm::ivec2(s, 0))
        join(q, right);
      if (level.centre(grid.nearest[static_cast<std::size_t>(down)]) == c + glm::ivec2(0, s))
        join(q, down);
    }
  out.size.assign(grid.size(), 0);
  for (int q = 0; q < n; ++q) {
    const int root = find(parent, q);
    parent[static_cast<std::size_t>(q)] = root;
    ++out.size[static_cast<std::size_t>(root)];
  }
}

}  // namespace texgen::synthesis::plane
