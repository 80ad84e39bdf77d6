#include "mesh/polygon_triangulation.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "mesh/polygon_ear_clipping.hpp"

namespace texgen::surfaces::detail {

namespace {

using Triangle = std::array<std::uint32_t, 3>;

std::vector<Triangle> fan(std::size_t n) {
  std::vector<Triangle> out;
  for (std::uint32_t i = 1; i + 1 < n; ++i) out.push_back({0, i, i + 1});
  return out;
}

}  // namespace

std::vector<Triangle> triangulate_polygon(std::span<const glm::dvec3> corners) {
  const std::size_t n = corners.size();
  if (n < 3) return {};
  if (n == 3) return {{0, 1, 2}};

  // Newell normal: robust plane of a non-planar or concave polygon.
  glm::dvec3 normal(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3& a = corners[i];
    const glm::dvec3& b = corners[(i + 1) % n];
    normal +=
        glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  const glm::dvec3 magnitude = glm::abs(normal);
  if (!(magnitude.x + magnitude.y + magnitude.z > 0.0)) return fan(n);  // also catches NaN

  // Project by dropping the dominant axis, keeping the polygon counter-clockwise in 2D.
  const int drop = magnitude.x >= magnitude.y && magnitude.x >= magnitude.z ? 0
                   : magnitude.y >= magnitude.z                             ? 1
                                                                            : 2;
  const int u_axis = (drop + 1) % 3;
  const int v_axis = (drop + 2) % 3;
  const bool flip = normal[drop] < 0.0;
  std::vector<glm::dvec2> p(n);
  for (std::size_t i = 0; i < n; ++i) {
    p[i] = {corners[i][u_axis], corners[i][v_axis]};
    if (flip) p[i].y = -p[i].y;
  }

  // Convex (every corner turns left): the fan from corner 0, which is what ear clipping
  // gives too, without the ear index.
  bool convex = true;
  for (std::size_t i = 0; i < n && convex; ++i) {
    convex = cross2(p[(i + n - 1) % n], p[i], p[(i + 1) % n]) > 0.0;
  }
  if (convex) return fan(n);

  return clip_ears(p);
}

}  // namespace texgen::surfaces::detail
