#include "atlas/layout.hpp"

#include <unordered_map>

namespace texgen::surfaces::detail {

ChartLayout make_chart_layout(const AtlasFaces& table, const ChartFaces& faces) {
  ChartLayout layout;
  layout.faces = faces;
  layout.corners.reserve(faces.size());
  std::unordered_map<std::uint32_t, std::uint32_t> local;
  local.reserve(faces.size() * 2);
  for (const std::uint32_t f : faces) {
    std::array<std::uint32_t, 3> corner{};
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t v = table.faces[f].vertex[k];
      const auto [it, inserted] =
          local.try_emplace(v, static_cast<std::uint32_t>(layout.vertices.size()));
      if (inserted) layout.vertices.push_back(v);
      corner[k] = it->second;
    }
    layout.corners.push_back(corner);
  }
  layout.uv.assign(layout.vertices.size(), glm::dvec2(0.0));
  return layout;
}

double twice_uv_area(const ChartLayout& layout, std::size_t i) {
  const auto& c = layout.corners[i];
  const glm::dvec2 a = layout.uv[c[0]];
  const glm::dvec2 e1 = layout.uv[c[1]] - a;
  const glm::dvec2 e2 = layout.uv[c[2]] - a;
  return e1.x * e2.y - e1.y * e2.x;
}

}  // namespace texgen::surfaces::detail
