#include "atlas/metrics.hpp"

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace texgen::surfaces::detail {

void StretchSum::add(const glm::dvec3 p[3], const glm::dvec2 uv[3]) {
  const double area = 0.5 * glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
  const double twice_uv =
      (uv[1].x - uv[0].x) * (uv[2].y - uv[0].y) - (uv[2].x - uv[0].x) * (uv[1].y - uv[0].y);
  area_3d_ += area;
  area_uv_ += 0.5 * std::abs(twice_uv);
  if (!(area > 0.0)) return;
  if (twice_uv == 0.0) {
    weighted_l2_squared_ = std::numeric_limits<double>::infinity();
    return;
  }
  // Sander et al.: dp/ds and dp/dt of the linear map from uv (s, t) to 3D.
  const glm::dvec3 dp_ds =
      (p[0] * (uv[1].y - uv[2].y) + p[1] * (uv[2].y - uv[0].y) + p[2] * (uv[0].y - uv[1].y)) /
      twice_uv;
  const glm::dvec3 dp_dt =
      (p[0] * (uv[2].x - uv[1].x) + p[1] * (uv[0].x - uv[2].x) + p[2] * (uv[1].x - uv[0].x)) /
      twice_uv;
  weighted_l2_squared_ += area * 0.5 * (glm::dot(dp_ds, dp_ds) + glm::dot(dp_dt, dp_dt));
}

void StretchSum::add(const StretchSum& other) {
  area_3d_ += other.area_3d_;
  area_uv_ += other.area_uv_;
  weighted_l2_squared_ += other.weighted_l2_squared_;
}

double StretchSum::l2_stretch() const {
  if (!(area_3d_ > 0.0)) return 1.0;
  // Scaling uvs by k divides every L2^2 by k^2; k^2 = area_3d / area_uv.
  return std::sqrt(weighted_l2_squared_ / area_3d_ * (area_uv_ / area_3d_));
}

ChartQuality measure_chart(const AtlasFaces& table, const ChartLayout& layout) {
  ChartQuality quality;
  double total = 0.0;
  for (std::size_t i = 0; i < layout.faces.size(); ++i) total += twice_uv_area(layout, i);
  const double orientation = total < 0.0 ? -1.0 : 1.0;
  for (std::size_t i = 0; i < layout.faces.size(); ++i) {
    const std::uint32_t f = layout.faces[i];
    const auto& c = layout.corners[i];
    const glm::dvec3 p[3] = {corner_position(table, f, 0), corner_position(table, f, 1),
                             corner_position(table, f, 2)};
    const glm::dvec2 uv[3] = {layout.uv[c[0]], layout.uv[c[1]], layout.uv[c[2]]};
    for (const glm::dvec2& t : uv) {
      if (!std::isfinite(t.x) || !std::isfinite(t.y)) quality.finite = false;
    }
    if (!(orientation * twice_uv_area(layout, i) > 0.0)) ++quality.flipped;
    quality.stretch.add(p, uv);
  }
  return quality;
}

void normalize_chart(const AtlasFaces& table, ChartLayout& layout) {
  double twice_uv = 0.0;
  double area_3d = 0.0;
  for (std::size_t i = 0; i < layout.faces.size(); ++i) {
    twice_uv += twice_uv_area(layout, i);
    area_3d += table.faces[layout.faces[i]].area;
  }
  if (twice_uv < 0.0) {
    for (glm::dvec2& t : layout.uv) t.x = -t.x;
    twice_uv = -twice_uv;
  }
  // Degenerate-only charts have no 3D area: keep their made-up size.
  if (!(area_3d > 0.0) || !(twice_uv > 0.0)) return;
  const double scale = std::sqrt(area_3d / (0.5 * twice_uv));
  for (glm::dvec2& t : layout.uv) t *= scale;
}

}  // namespace texgen::surfaces::detail
