#include "mesh/polygon_splitter.hpp"

#include <algorithm>

#include "mesh/polygon_triangulation.hpp"

namespace texgen::surfaces::detail {

namespace {

std::uint64_t edge_key(std::uint64_t a, std::uint64_t b) {
  return (std::min(a, b) << 32) | std::max(a, b);
}

// Each start is a whole triangulation: trying every one is only worth it for ordinary polygons.
constexpr std::size_t kMaxRotatedCorners = 16;

}  // namespace

PolygonSplitter::PolygonSplitter(const RawMesh& raw) {
  bool any_polygon = false;
  for (std::size_t f = 0; f < raw.face_count() && !any_polygon; ++f) {
    any_polygon = raw.face(f).size() > 3;
  }
  if (!any_polygon) return;
  taken_edges_.reserve(raw.corner_count());
  for (std::size_t f = 0; f < raw.face_count(); ++f) {
    const auto face = raw.face(f);
    for (std::size_t k = 0; k < face.size(); ++k) {
      taken_edges_.insert(edge_key(face[k], face[(k + 1) % face.size()]));
    }
  }
}

std::vector<std::array<std::uint32_t, 3>> PolygonSplitter::split(
    std::span<const std::uint32_t> vertices, std::span<const glm::dvec3> points) {
  const std::size_t n = points.size();
  if (n <= 3) return triangulate_polygon(points);
  const auto is_side = [n](std::uint32_t i, std::uint32_t j) {
    return (i + 1) % n == j || (j + 1) % n == i;
  };
  std::vector<glm::dvec3> rotated(n);
  std::vector<std::array<std::uint32_t, 3>> first_choice;
  const std::size_t tries = n <= kMaxRotatedCorners ? n : 1;
  for (std::size_t r = 0; r < tries; ++r) {
    for (std::size_t k = 0; k < n; ++k) rotated[k] = points[(k + r) % n];
    auto triangles = triangulate_polygon(rotated);
    for (auto& t : triangles) {
      for (auto& corner : t) corner = static_cast<std::uint32_t>((corner + r) % n);
    }
    bool all_new = true;
    for (const auto& t : triangles) {
      for (std::size_t e = 0; e < 3 && all_new; ++e) {
        const std::uint32_t i = t[e];
        const std::uint32_t j = t[(e + 1) % 3];
        all_new = is_side(i, j) || !taken_edges_.contains(edge_key(vertices[i], vertices[j]));
      }
    }
    if (r == 0) first_choice = triangles;
    if (all_new || r + 1 == tries) {
      const auto& chosen = all_new ? triangles : first_choice;
      for (const auto& t : chosen) {
        for (std::size_t e = 0; e < 3; ++e) {
          if (!is_side(t[e], t[(e + 1) % 3])) {
            taken_edges_.insert(edge_key(vertices[t[e]], vertices[t[(e + 1) % 3]]));
          }
        }
      }
      return chosen;
    }
  }
  return first_choice;  // not reached
}

}  // namespace texgen::surfaces::detail
