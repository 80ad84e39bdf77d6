#include "surface/surface_start.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <queue>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>

#include "plane/level_grid.hpp"
#include "texgen/surfaces/closest_point/surface_locator.hpp"

namespace texgen::synthesis::surface {

glm::ivec2 valid_centre(const plane::StackLevel& stack, glm::dvec2 c) {
  const auto clamp_axis = [](double v, int low, int count) {
    return std::clamp(static_cast<int>(std::lround(v)), low, low + count - 1);
  };
  return {clamp_axis(c.x, stack.margin, stack.valid_width),
          clamp_axis(c.y, stack.margin, stack.valid_height)};
}

std::vector<glm::ivec2> patch_start(const SurfaceLevel& level, const plane::StackLevel& stack,
                                    double texel_size, double patch_texels, std::uint64_t seed) {
  const int n = level.vertex_count();
  double area = 0.0;
  for (const surfaces::TriMesh::FaceHandle f : level.mesh.faces()) {
    area += level.mesh.calc_face_area(f);
  }
  const double patch = patch_texels * texel_size;
  const auto seeds = static_cast<std::size_t>(
      std::clamp(std::ceil(area / (patch * patch)), 1.0, static_cast<double>(std::max(n, 1))));
  // The seeds: the vertices of least hash.
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::vector<std::uint64_t> key(order.size());
  for (std::size_t i = 0; i < key.size(); ++i) key[i] = plane::mix(seed, 0x5EED, i);
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(seeds), order.end(),
                    [&](int a, int b) {
                      return key[static_cast<std::size_t>(a)] < key[static_cast<std::size_t>(b)];
                    });

  std::vector<double> distance(static_cast<std::size_t>(n), std::numeric_limits<double>::max());
  std::vector<glm::dvec2> coord(static_cast<std::size_t>(n), glm::dvec2(0.0));
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  const int centres = static_cast<int>(stack.centre_count());
  for (std::size_t s = 0; s < seeds; ++s) {
    const auto v = static_cast<std::size_t>(order[s]);
    distance[v] = 0.0;
    const glm::ivec2 c = stack.centre(plane::pick(plane::mix(seed, 0xC0DE, s), centres));
    coord[v] = glm::dvec2(c);
    heap.push({0.0, order[s]});
  }
  while (!heap.empty()) {
    const auto [d, w] = heap.top();
    heap.pop();
    const auto wi = static_cast<std::size_t>(w);
    if (d > distance[wi]) continue;
    for (int k = level.ring_start[wi]; k < level.ring_start[wi + 1]; ++k) {
      const auto nb = static_cast<std::size_t>(level.ring[static_cast<std::size_t>(k)]);
      const glm::dvec3 e = level.position[nb] - level.position[wi];
      const double nd = d + glm::length(e);
      if (nd < distance[nb]) {
        distance[nb] = nd;
        coord[nb] = coord[wi] + level.exemplar_offset(w, e, texel_size);
        heap.push({nd, static_cast<int>(nb)});
      }
    }
  }
  std::vector<glm::ivec2> out(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = valid_centre(stack, coord[i]);
  return out;
}

std::vector<glm::ivec2> upsample_coordinates(const SurfaceLevel& coarse,
                                             const std::vector<glm::ivec2>& coarse_coord,
                                             const SurfaceLevel& fine,
                                             const plane::StackLevel& fine_stack,
                                             double texel_size) {
  const surfaces::SurfaceLocator locator(coarse.mesh);
  std::vector<surfaces::SurfacePoint> nearest(fine.position.size());
  locator.closest(fine.position, nearest);
  std::vector<glm::ivec2> out(fine.position.size());
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, out.size(), 256),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t v = range.begin(); v < range.end(); ++v) {
          const surfaces::SurfacePoint& p = nearest[v];
          const std::array<std::size_t, 3> corner = locator.face_vertices(p.face);
          const auto k = static_cast<std::size_t>(
              std::max_element(p.barycentric.begin(), p.barycentric.end()) - p.barycentric.begin());
          const int u = static_cast<int>(corner[k]);
          const glm::dvec3 e = fine.position[v] - coarse.position[static_cast<std::size_t>(u)];
          out[v] = valid_centre(fine_stack, glm::dvec2(coarse_coord[static_cast<std::size_t>(u)]) +
                                                coarse.exemplar_offset(u, e, texel_size));
        }
      });
  return out;
}

}  // namespace texgen::synthesis::surface
