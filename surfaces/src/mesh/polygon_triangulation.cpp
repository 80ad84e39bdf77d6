#include "mesh/polygon_triangulation.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace texgen::surfaces::detail {

namespace {

using Triangle = std::array<std::uint32_t, 3>;

std::vector<Triangle> fan(std::size_t n) {
  std::vector<Triangle> out;
  for (std::uint32_t i = 1; i + 1 < n; ++i) out.push_back({0, i, i + 1});
  return out;
}

double cross2(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Inside or on the boundary of the counter-clockwise triangle abc.
bool in_triangle(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b,
                 const glm::dvec2& c) {
  return cross2(a, b, p) >= 0.0 && cross2(b, c, p) >= 0.0 && cross2(c, a, p) >= 0.0;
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
  // below gives too, in linear rather than quadratic time (a 100 000-corner cap).
  bool convex = true;
  for (std::size_t i = 0; i < n && convex; ++i) {
    convex = cross2(p[(i + n - 1) % n], p[i], p[(i + 1) % n]) > 0.0;
  }
  if (convex) return fan(n);

  std::vector<std::uint32_t> remaining(n);
  for (std::uint32_t i = 0; i < n; ++i) remaining[i] = i;
  std::vector<Triangle> out;
  out.reserve(n - 2);
  while (remaining.size() > 3) {
    const std::size_t m = remaining.size();
    bool clipped = false;
    // Start at position 1 so a convex polygon becomes the fan from corner 0.
    for (std::size_t k = 1; k <= m && !clipped; ++k) {
      const std::size_t at = k % m;
      const std::uint32_t ia = remaining[(at + m - 1) % m];
      const std::uint32_t ib = remaining[at];
      const std::uint32_t ic = remaining[(at + 1) % m];
      if (!(cross2(p[ia], p[ib], p[ic]) > 0.0)) continue;  // reflex or flat corner
      bool blocked = false;
      for (const std::uint32_t other : remaining) {
        if (other == ia || other == ib || other == ic) continue;
        if (p[other] == p[ia] || p[other] == p[ib] || p[other] == p[ic]) continue;
        if (in_triangle(p[other], p[ia], p[ib], p[ic])) {
          blocked = true;
          break;
        }
      }
      if (blocked) continue;
      out.push_back({ia, ib, ic});
      remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(at));
      clipped = true;
    }
    if (!clipped) {
      // Self-intersecting or degenerate rest: fan it so every corner is still covered.
      for (std::size_t i = 1; i + 1 < remaining.size(); ++i) {
        out.push_back({remaining[0], remaining[i], remaining[i + 1]});
      }
      return out;
    }
  }
  out.push_back({remaining[0], remaining[1], remaining[2]});
  return out;
}

}  // namespace texgen::surfaces::detail
