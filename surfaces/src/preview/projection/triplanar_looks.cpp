#include "preview/projection/triplanar_looks.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "preview/mip.hpp"

namespace texgen::surfaces::render_detail {

namespace {

constexpr double kNegligibleWeight = 1e-5;

/// The volume gradient g (per object unit) turned into the surface gradient at n.
glm::dvec3 surface_gradient(const glm::dvec3& n, const glm::dvec3& g) {
  return g - n * glm::dot(n, g);
}

}  // namespace

std::array<AxisProjection, 3> axis_projections(const TriplanarMapping& mapping,
                                               const SurfacePoint& point) {
  const glm::dvec3& n = point.normal;
  const glm::dvec3 q = (point.position - mapping.origin) * mapping.tiles_per_unit;
  std::array<AxisProjection, 3> axes;
  double total = 0.0;
  for (int a = 0; a < 3; ++a) {
    AxisProjection& axis = axes[static_cast<std::size_t>(a)];
    const double s = n[a] < 0.0 ? -1.0 : 1.0;
    if (a == 0) {
      axis.u_axis = {0.0, 0.0, -s};
      axis.v_axis = {0.0, 1.0, 0.0};
    } else if (a == 1) {
      axis.u_axis = {1.0, 0.0, 0.0};
      axis.v_axis = {0.0, 0.0, -s};
    } else {
      axis.u_axis = {s, 0.0, 0.0};
      axis.v_axis = {0.0, 1.0, 0.0};
    }
    axis.weight = std::pow(std::abs(n[a]), mapping.sharpness);
    total += axis.weight;
  }
  double kept = 0.0;
  for (AxisProjection& axis : axes) {
    axis.weight = total > 0.0 ? axis.weight / total : 1.0 / 3.0;
    if (axis.weight < kNegligibleWeight) axis.weight = 0.0;
    kept += axis.weight;
  }
  for (AxisProjection& axis : axes) {
    axis.weight /= kept;
    if (axis.weight == 0.0) continue;
    const double k = mapping.tiles_per_unit;
    const double kv = k / mapping.aspect;
    axis.uv = {glm::dot(q, axis.u_axis) + 0.5, glm::dot(q, axis.v_axis) / mapping.aspect + 0.5};
    axis.duv_dx = {k * glm::dot(point.dp_dx, axis.u_axis), kv * glm::dot(point.dp_dx, axis.v_axis)};
    axis.duv_dy = {k * glm::dot(point.dp_dy, axis.u_axis), kv * glm::dot(point.dp_dy, axis.v_axis)};
  }
  return axes;
}

void looks_from_triplanar(const PreviewSurface& surface, std::span<const SurfacePoint> points,
                          std::span<SurfaceLook> looks) {
  const PreviewMaps& maps = *surface.maps;
  const TriplanarMapping& mapping = *surface.triplanar;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const SurfacePoint& p = points[i];
    const glm::dvec3& n = p.normal;
    glm::dvec3 albedo(0.0), gradient(0.0);
    for (const AxisProjection& axis : axis_projections(mapping, p)) {
      if (axis.weight == 0.0) continue;
      const double lod =
          lod_from_derivatives(axis.duv_dx, axis.duv_dy, maps.width(), maps.height());
      float color[3];
      maps.basecolor().sample(axis.uv, lod, color);
      albedo += axis.weight * glm::dvec3(color[0], color[1], color[2]);
      if (surface.normals == NormalSource::bump) {
        // Height per uv unit -> per object unit along the projection's axes.
        const glm::dvec3 h = maps.height_map().value_and_gradient(axis.uv, lod);
        const glm::dvec3 g = surface.bump_scale * mapping.tiles_per_unit *
                             (h.y * axis.u_axis + h.z / mapping.aspect * axis.v_axis);
        gradient += axis.weight * surface_gradient(n, g);
      } else if (surface.normals == NormalSource::normal_map) {
        // The tangent-space normal t over the projection plane is the height field with
        // slopes (-t.x / t.z, -t.y / t.z) along +u and +v.
        float t[3];
        maps.normal_map().sample(axis.uv, lod, t);
        const double tz = std::max(static_cast<double>(t[2]), 1e-3);
        const glm::dvec3 g = -(static_cast<double>(t[0]) / tz) * axis.u_axis -
                             (static_cast<double>(t[1]) / tz) * axis.v_axis;
        gradient += axis.weight * surface_gradient(n, g);
      }
    }
    looks[i].albedo = albedo;
    const glm::dvec3 bumped = n - gradient;
    const double length = glm::length(bumped);
    looks[i].normal = length > 1e-12 && std::isfinite(length) ? bumped / length : n;
  }
}

}  // namespace texgen::surfaces::render_detail
