#include "preview/lighting.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include "preview/mip.hpp"
#include "preview/sampling.hpp"
#include "preview/streams.hpp"

namespace texgen::surfaces::render_detail {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Origin offset for rays leaving `point`: relative to the scene and to the coordinates.
double offset_for(const SceneData& data, const glm::dvec3& point) {
  const double magnitude = std::max({std::abs(point.x), std::abs(point.y), std::abs(point.z)});
  return data.ray_offset + 1e-6 * magnitude;
}

void add_sample(LightingScratch& scratch, const SceneData& data, const SurfacePoint& point,
                const SurfaceLook& look, std::uint32_t point_index, std::uint32_t light_index,
                const Light& light, const glm::dvec3& light_position, bool directional,
                double weight) {
  LightSample sample;
  if (directional) {
    sample.to_light = -light.direction;
    sample.distance = kInfinity;
  } else {
    const glm::dvec3 offset = light_position - point.position;
    sample.distance = glm::length(offset);
    sample.to_light = sample.distance > 0.0 ? offset / sample.distance : look.normal;
  }
  sample.factor =
      weight * attenuation(light, sample.distance) * spot_factor(light, sample.to_light);
  std::int32_t ray = -1;
  if (light.shadows && sample.factor > 0.0 && glm::dot(look.normal, sample.to_light) > 0.0) {
    const double offset = offset_for(data, point.position);
    const glm::dvec3 origin = point.position + point.geometric_normal * offset;
    const double far = directional ? kInfinity : sample.distance - 2.0 * offset;
    if (far > 0.0) {
      ray = static_cast<std::int32_t>(scratch.rays.size());
      scratch.rays.push_back(make_ray(origin, sample.to_light, 0.0, far));
    }
  }
  scratch.entries.push_back({point_index, light_index, ray, sample});
}

}  // namespace

glm::dvec3 environment_color(const PreviewEnvironment& environment, const glm::dvec3& d) {
  const double u = 0.5 + std::atan2(d.x, -d.z) / (2.0 * std::numbers::pi);
  const double v = 0.5 + std::asin(std::clamp(d.y, -1.0, 1.0)) / std::numbers::pi;
  float rgb[3];
  // Longitude wraps; latitude stops at the poles.
  environment.image().bilinear(0, {u, v}, rgb, MipPyramid::Rows::clamp);
  return {rgb[0], rgb[1], rgb[2]};
}

std::size_t light_points(const SceneData& data, const PreviewSurface& surface, const LightRig& rig,
                         const glm::dvec3& eye, std::span<const SurfacePoint> points,
                         std::span<const SurfaceLook> looks, std::span<const std::uint64_t> seeds,
                         std::span<glm::dvec3> colors, LightingScratch& scratch) {
  scratch.entries.clear();
  scratch.rays.clear();
  // Light-major: each light's rays form a coherent run of the stream. Every point still
  // receives its lights' terms in light order, so the sums do not depend on this order.
  for (std::uint32_t k = 0; k < rig.lights.size(); ++k) {
    const Light& light = rig.lights[k];
    for (std::uint32_t i = 0; i < points.size(); ++i) {
      switch (light.kind) {
        case LightKind::ambient:
          scratch.entries.push_back({i, k, -1, LightSample{looks[i].normal, 0.0, 1.0}});
          break;
        case LightKind::directional:
          add_sample(scratch, data, points[i], looks[i], i, k, light, {}, true, 1.0);
          break;
        case LightKind::point:
        case LightKind::spot:
          add_sample(scratch, data, points[i], looks[i], i, k, light, light.position, false, 1.0);
          break;
        case LightKind::area: {
          const int strata = light.samples * light.samples;
          const double weight = 1.0 / strata;
          for (int s = 0; s < strata; ++s) {
            const glm::dvec2 jitter = hash_unit2(seeds[i], k, static_cast<std::uint64_t>(s));
            const glm::dvec2 cell = stratified(s, strata, jitter);
            const glm::dvec3 position =
                light.position + (cell.x - 0.5) * light.edge_u + (cell.y - 0.5) * light.edge_v;
            add_sample(scratch, data, points[i], looks[i], i, k, light, position, false, weight);
          }
          break;
        }
      }
    }
  }
  occluded_coherent(data, scratch.context, scratch.rays);

  const Material& material = surface.material;
  for (std::size_t i = 0; i < points.size(); ++i) {
    colors[i] = glm::dvec3(material.ka) * looks[i].albedo * glm::dvec3(rig.global_ambient);
  }
  for (const LightingScratch::Entry& entry : scratch.entries) {
    const SurfacePoint& point = points[entry.point];
    const SurfaceLook& look = looks[entry.point];
    const glm::dvec3 v = glm::normalize(eye - point.position);
    const PhongTerms terms = phong_terms(material, look.albedo, look.normal, v,
                                         entry.sample.to_light, rig.lights[entry.light]);
    const bool visible =
        entry.ray < 0 || !is_occluded(scratch.rays[static_cast<std::size_t>(entry.ray)]);
    colors[entry.point] +=
        entry.sample.factor * (terms.ambient + (visible ? terms.direct : glm::dvec3(0.0)));
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (surface.environment != nullptr && surface.material.reflectivity > 0.0) {
      const glm::dvec3 v = glm::normalize(eye - points[i].position);
      const glm::dvec3& n = looks[i].normal;
      const glm::dvec3 mirror = 2.0 * glm::dot(n, v) * n - v;
      colors[i] += surface.material.reflectivity * glm::dvec3(material.ks) *
                   environment_color(*surface.environment, mirror);
    }
    colors[i] = glm::clamp(colors[i], glm::dvec3(0.0), glm::dvec3(1.0));
  }
  return scratch.rays.size();
}

}  // namespace texgen::surfaces::render_detail
