#include <algorithm>
#include <numeric>
#include <utility>

#include "quality/field_figures.hpp"

namespace texgen::synthesis::detail {
namespace {

int find_root(std::vector<int>& parent, int x) {
  while (parent[static_cast<size_t>(x)] != x) {
    parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
    x = parent[static_cast<size_t>(x)];
  }
  return x;
}

void join(std::vector<int>& parent, int a, int b) {
  const int ra = find_root(parent, a), rb = find_root(parent, b);
  if (ra != rb) parent[static_cast<size_t>(ra)] = rb;
}

}  // namespace

CopyFigures copy_figures(const std::vector<int>& nearest, int columns, int rows,
                         int exemplar_columns, int min_area) {
  const int count = columns * rows;
  auto offset = [&](int p) {
    const int n = nearest[static_cast<size_t>(p)];
    return std::make_pair(n / exemplar_columns - p / columns, n % exemplar_columns - p % columns);
  };
  std::vector<int> parent(static_cast<size_t>(count));
  std::iota(parent.begin(), parent.end(), 0);
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < columns; ++x) {
      const int p = y * columns + x;
      if (x + 1 < columns && offset(p) == offset(p + 1)) join(parent, p, p + 1);
      if (y + 1 < rows && offset(p) == offset(p + columns)) join(parent, p, p + columns);
    }
  }
  std::vector<int> area(static_cast<size_t>(count), 0);
  for (int p = 0; p < count; ++p) ++area[static_cast<size_t>(find_root(parent, p))];
  long long inside = 0;
  int largest = 0;
  double sum = 0;
  for (int p = 0; p < count; ++p) {
    const int a = area[static_cast<size_t>(find_root(parent, p))];
    if (a >= min_area) ++inside;
    largest = std::max(largest, a);
    sum += a;
  }
  CopyFigures figures;
  figures.fraction = static_cast<double>(inside) / count;
  figures.largest = static_cast<double>(largest) / count;
  figures.mean_region = sum / count;
  return figures;
}

}  // namespace texgen::synthesis::detail
