#include "surface/neighbourhood_tables.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>

#include "texgen/surfaces/direction_field/tangent_transport.hpp"

namespace texgen::synthesis::surface {
namespace {

/// A vertex of an unfolded disc.
struct DiscVertex {
  int vertex;
  glm::dvec2 at;    ///< texels in the centre's frame (right, up)
  double rotation;  ///< angle of this vertex's right axis in the centre's frame carried here
};

/// Scratch space of one thread.
struct DiscWork {
  std::vector<int> slot;  ///< per vertex: index into disc, valid when stamp matches
  std::vector<int> stamp;
  std::vector<double> distance;
  int token = 0;
  std::vector<DiscVertex> disc;
};

void unfold_disc(const SurfaceLevel& level, int centre, double texel_size, double reach,
                 DiscWork& work) {
  ++work.token;
  work.disc.clear();
  const auto c = static_cast<std::size_t>(centre);
  using Entry = std::pair<double, int>;  // (distance, disc index)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  std::vector<bool> done;
  const auto visit = [&](int v, double d, glm::dvec2 at) {
    const auto i = static_cast<std::size_t>(v);
    if (work.stamp[i] != work.token) {
      work.stamp[i] = work.token;
      work.slot[i] = static_cast<int>(work.disc.size());
      work.disc.push_back({v, at, 0.0});
      work.distance.push_back(d);
      done.push_back(false);
      heap.push({d, work.slot[i]});
    } else if (d < work.distance[static_cast<std::size_t>(work.slot[i])]) {
      const auto s = static_cast<std::size_t>(work.slot[i]);
      if (done[s]) return;
      work.distance[s] = d;
      work.disc[s].at = at;
      heap.push({d, work.slot[i]});
    }
  };
  work.distance.clear();
  visit(centre, 0.0, glm::dvec2(0.0));
  while (!heap.empty()) {
    const auto [d, s] = heap.top();
    heap.pop();
    const auto si = static_cast<std::size_t>(s);
    if (done[si] || d > work.distance[si]) continue;
    done[si] = true;
    const int w = work.disc[si].vertex;
    const auto wi = static_cast<std::size_t>(w);
    const glm::dvec3 right =
        surfaces::transport_tangent(level.right[c], level.normal[c], level.normal[wi]);
    const glm::dvec3 up =
        surfaces::transport_tangent(level.up[c], level.normal[c], level.normal[wi]);
    work.disc[si].rotation =
        std::atan2(glm::dot(level.right[wi], up), glm::dot(level.right[wi], right));
    const glm::dvec2 at = work.disc[si].at;
    for (int k = level.ring_start[wi]; k < level.ring_start[wi + 1]; ++k) {
      const int nb = level.ring[static_cast<std::size_t>(k)];
      const glm::dvec3 e = level.position[static_cast<std::size_t>(nb)] - level.position[wi];
      const double nd = d + glm::length(e);
      if (nd > reach) continue;
      visit(nb, nd, at + glm::dvec2(glm::dot(e, right), glm::dot(e, up)) / texel_size);
    }
  }
}

/// Vector (right, up) in the centre's frame -> exemplar texels (column, row) in the frame
/// of a disc vertex rotated by `rotation` from it.
glm::vec2 to_exemplar(glm::dvec2 w, double rotation) {
  const double cs = std::cos(rotation), sn = std::sin(rotation);
  const glm::dvec2 local{w.x * cs + w.y * sn, -w.x * sn + w.y * cs};
  return glm::vec2(static_cast<float>(local.x), static_cast<float>(-local.y));
}

}  // namespace

NeighbourhoodTables build_neighbourhood_tables(const SurfaceLevel& level, double texel_size,
                                               int radius, int spacing) {
  const int n = level.vertex_count();
  const int edge = 2 * radius + 1;
  NeighbourhoodTables t;
  t.samples = edge * edge;
  t.sample_vertex.resize(static_cast<std::size_t>(n) * static_cast<std::size_t>(t.samples));
  t.sample_offset.resize(t.sample_vertex.size());
  // The mean edge decides how far the nearest vertex to a corner sample can be.
  double edge_sum = 0.0;
  for (int v = 0; v < n; ++v)
    for (int k = level.ring_start[static_cast<std::size_t>(v)];
         k < level.ring_start[static_cast<std::size_t>(v) + 1]; ++k)
      edge_sum += glm::length(
          level.position[static_cast<std::size_t>(level.ring[static_cast<std::size_t>(k)])] -
          level.position[static_cast<std::size_t>(v)]);
  const double mean_edge =
      level.ring.empty() ? 0.0 : edge_sum / static_cast<double>(level.ring.size());
  const double reach = texel_size * radius * spacing * std::sqrt(2.0) + 1.5 * mean_edge;
  const double candidate_reach = 1.6 * mean_edge / texel_size;  // texels

  std::vector<std::vector<int>> cand_vertex(static_cast<std::size_t>(n));
  std::vector<std::vector<glm::vec2>> cand_offset(static_cast<std::size_t>(n));
  std::vector<int> disc_size(static_cast<std::size_t>(n));
  tbb::enumerable_thread_specific<DiscWork> works([&] {
    DiscWork w;
    w.slot.assign(static_cast<std::size_t>(n), 0);
    w.stamp.assign(static_cast<std::size_t>(n), 0);
    return w;
  });
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 64), [&](const tbb::blocked_range<int>& range) {
    DiscWork& work = works.local();
    for (int v = range.begin(); v < range.end(); ++v) {
      unfold_disc(level, v, texel_size, reach, work);
      const auto vi = static_cast<std::size_t>(v);
      disc_size[vi] = static_cast<int>(work.disc.size());
      for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
          const glm::dvec2 sample{dx * spacing, -dy * spacing};
          std::size_t best = 0;
          double best_d = std::numeric_limits<double>::max();
          for (std::size_t k = 0; k < work.disc.size(); ++k) {
            const glm::dvec2 d = work.disc[k].at - sample;
            const double dd = glm::dot(d, d);
            if (dd < best_d) {
              best_d = dd;
              best = k;
            }
          }
          const std::size_t s = vi * static_cast<std::size_t>(t.samples) +
                                static_cast<std::size_t>((dy + radius) * edge + dx + radius);
          t.sample_vertex[s] = work.disc[best].vertex;
          t.sample_offset[s] = to_exemplar(sample - work.disc[best].at, work.disc[best].rotation);
        }
      for (std::size_t k = 1; k < work.disc.size(); ++k) {
        if (glm::length(work.disc[k].at) > candidate_reach) continue;
        cand_vertex[vi].push_back(work.disc[k].vertex);
        cand_offset[vi].push_back(to_exemplar(-work.disc[k].at, work.disc[k].rotation));
      }
    }
  });
  t.candidate_start.assign(static_cast<std::size_t>(n) + 1, 0);
  double total = 0.0;
  for (int v = 0; v < n; ++v) {
    const auto vi = static_cast<std::size_t>(v);
    t.candidate_vertex.insert(t.candidate_vertex.end(), cand_vertex[vi].begin(),
                              cand_vertex[vi].end());
    t.candidate_offset.insert(t.candidate_offset.end(), cand_offset[vi].begin(),
                              cand_offset[vi].end());
    t.candidate_start[vi + 1] = static_cast<int>(t.candidate_vertex.size());
    total += disc_size[vi];
  }
  t.mean_disc_size = n > 0 ? total / n : 0.0;
  return t;
}

}  // namespace texgen::synthesis::surface
