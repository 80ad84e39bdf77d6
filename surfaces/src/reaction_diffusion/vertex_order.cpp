// Reverse Cuthill-McKee ordering of a sparse operator's graph.

#include "reaction_diffusion/vertex_order.hpp"

#include <algorithm>

namespace texgen::surfaces::rd::detail {
namespace {

struct Graph {
  std::vector<int> start, neighbours, degree;
};

Graph graph_of(const Eigen::SparseMatrix<double, Eigen::RowMajor>& m) {
  Graph g;
  const int n = static_cast<int>(m.rows());
  g.start.assign(static_cast<std::size_t>(n) + 1, 0);
  g.degree.assign(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(m, i); it; ++it) {
      if (it.col() != i) g.neighbours.push_back(static_cast<int>(it.col()));
    }
    g.start[static_cast<std::size_t>(i) + 1] = static_cast<int>(g.neighbours.size());
    g.degree[static_cast<std::size_t>(i)] =
        g.start[static_cast<std::size_t>(i) + 1] - g.start[static_cast<std::size_t>(i)];
  }
  return g;
}

/// Breadth-first search from `root` over the cells whose stamp is not `stamp_value` (they
/// get it), visiting each cell's neighbours by increasing (degree, index). Appends the cells
/// to `out` in visiting order; returns where the last level starts in `out`, and the number of
/// levels in `levels`.
std::size_t breadth_first(const Graph& g, int root, std::vector<int>& stamp, int stamp_value,
                          std::vector<int>& out, int& levels) {
  auto at = [](int i) { return static_cast<std::size_t>(i); };
  const std::size_t first = out.size();
  out.push_back(root);
  stamp[at(root)] = stamp_value;
  std::vector<int> next;
  levels = 1;
  std::size_t level_begin = first, level_end = out.size();
  for (std::size_t k = first; k < out.size(); ++k) {
    if (k == level_end) ++levels, level_begin = k, level_end = out.size();
    const int v = out[k];
    next.clear();
    for (int e = g.start[at(v)]; e < g.start[at(v) + 1]; ++e) {
      const int w = g.neighbours[at(e)];
      if (stamp[at(w)] != stamp_value) {
        stamp[at(w)] = stamp_value;
        next.push_back(w);
      }
    }
    std::sort(next.begin(), next.end(), [&](int x, int y) {
      return g.degree[at(x)] != g.degree[at(y)] ? g.degree[at(x)] < g.degree[at(y)] : x < y;
    });
    out.insert(out.end(), next.begin(), next.end());
  }
  return level_begin;
}

}  // namespace

std::vector<int> reverse_cuthill_mckee(
    const Eigen::SparseMatrix<double, Eigen::RowMajor>& stiffness) {
  auto at = [](int i) { return static_cast<std::size_t>(i); };
  const Graph g = graph_of(stiffness);
  const int n = static_cast<int>(stiffness.rows());
  // Stamps: -1 free; 0, 1, ... one per probing search; kPlaced once ordered.
  constexpr int kPlaced = 1 << 30;
  std::vector<int> stamp(at(n), -1);
  std::vector<int> order, probe;
  order.reserve(at(n));
  int search = 0;
  for (int seed = 0; seed < n; ++seed) {
    if (stamp[at(seed)] == kPlaced) continue;
    // The component of `seed` and its cell of lowest degree.
    int levels = 0;
    probe.clear();
    breadth_first(g, seed, stamp, search++, probe, levels);
    int root = seed;
    for (const int v : probe) {
      if (g.degree[at(v)] < g.degree[at(root)]) root = v;
    }
    // George-Liu: move the root to the last level's cell of lowest degree while that
    // lengthens the search (a pseudo-peripheral cell); a few rounds suffice.
    int depth = 0;
    for (int round = 0; round < 8; ++round) {
      probe.clear();
      const std::size_t last = breadth_first(g, root, stamp, search++, probe, levels);
      if (levels <= depth) break;
      depth = levels;
      int candidate = probe[last];
      for (std::size_t k = last; k < probe.size(); ++k) {
        if (g.degree[at(probe[k])] < g.degree[at(candidate)]) candidate = probe[k];
      }
      if (candidate == root) break;
      root = candidate;
    }
    breadth_first(g, root, stamp, kPlaced, order, levels);
  }
  std::reverse(order.begin(), order.end());
  return order;
}

}  // namespace texgen::surfaces::rd::detail
