#include "preview/surface.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "preview/mip.hpp"
#include "preview/projection/triplanar_looks.hpp"

namespace texgen::surfaces::render_detail {

glm::dvec3 bump_normal(const glm::dvec3& n, const FaceTangents& tangents, double dh_du,
                       double dh_dv) {
  const glm::dvec3& pu = tangents.dp_du;
  const glm::dvec3& pv = tangents.dp_dv;
  const double jacobian = glm::dot(n, glm::cross(pu, pv));
  if (!(std::abs(jacobian) > 1e-300) || tangents.degenerate_uvs) return n;
  const glm::dvec3 gradient = (dh_du * glm::cross(pv, n) + dh_dv * glm::cross(n, pu)) / jacobian;
  const glm::dvec3 bumped = n - gradient;
  const double length = glm::length(bumped);
  return length > 0.0 && std::isfinite(length) ? bumped / length : n;
}

glm::dvec3 bump_normal_from_gradient(const glm::dvec3& n, const glm::dvec3& gradient) {
  const glm::dvec3 bumped = n - (gradient - n * glm::dot(n, gradient));
  const double length = glm::length(bumped);
  return length > 0.0 && std::isfinite(length) ? bumped / length : n;
}

namespace {

void looks_from_maps(const SceneData& data, const PreviewSurface& surface,
                     std::span<const SurfacePoint> points, std::span<SurfaceLook> looks) {
  const PreviewMaps& maps = *surface.maps;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const SurfacePoint& p = points[i];
    const double lod = lod_from_derivatives(p.duv_dx, p.duv_dy, maps.width(), maps.height());
    float color[3];
    maps.basecolor().sample(p.uv, lod, color);
    looks[i].albedo = glm::dvec3(color[0], color[1], color[2]);
    looks[i].normal = p.normal;
    const FaceTangents& tangents = data.tangents[p.triangle];
    if (surface.normals == NormalSource::bump) {
      const glm::dvec3 h = maps.height_map().value_and_gradient(p.uv, lod);
      looks[i].normal =
          bump_normal(p.normal, tangents, surface.bump_scale * h.y, surface.bump_scale * h.z);
    } else if (surface.normals == NormalSource::normal_map) {
      float t[3];
      maps.normal_map().sample(p.uv, lod, t);
      const ShadingFrame frame = shading_frame(p.normal, tangents);
      const glm::dvec3 mapped = static_cast<double>(t[0]) * glm::dvec3(frame.tangent) +
                                static_cast<double>(t[1]) * glm::dvec3(frame.bitangent) +
                                static_cast<double>(t[2]) * p.normal;
      const double length = glm::length(mapped);
      if (length > 1e-12) looks[i].normal = mapped / length;
    }
  }
}

void looks_from_field(const SceneData& data, const PreviewSurface& surface,
                      std::span<const SurfacePoint> points, std::span<SurfaceLook> looks,
                      LookScratch& scratch) {
  scratch.samples.resize(points.size());
  scratch.values.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const SurfacePoint& p = points[i];
    core::SurfaceSample& s = scratch.samples[i];
    s.position = p.position;
    s.normal = glm::vec3(p.normal);
    if (data.has_uvs) {
      const ShadingFrame frame = shading_frame(p.normal, data.tangents[p.triangle]);
      s.tangent = frame.tangent;
      s.bitangent = frame.bitangent;
    }
    s.uv = glm::vec2(p.uv);
    s.footprint = static_cast<float>(std::max(glm::length(p.dp_dx), glm::length(p.dp_dy)));
  }
  surface.field->evaluate(scratch.samples, scratch.values);
  const bool bump = surface.normals == NormalSource::bump && surface.field->has_analytic_gradient();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const core::FieldSample& v = scratch.values[i];
    looks[i].albedo = glm::dvec3(v.color);
    looks[i].normal =
        bump ? bump_normal_from_gradient(points[i].normal,
                                         surface.bump_scale * glm::dvec3(v.height_gradient))
             : points[i].normal;
  }
}

}  // namespace

void surface_looks(const SceneData& data, const PreviewSurface& surface,
                   std::span<const SurfacePoint> points, std::span<SurfaceLook> looks,
                   LookScratch& scratch) {
  if (surface.maps != nullptr && surface.triplanar) {
    looks_from_triplanar(surface, points, looks);
  } else if (surface.maps != nullptr) {
    looks_from_maps(data, surface, points, looks);
  } else if (surface.field != nullptr) {
    looks_from_field(data, surface, points, looks, scratch);
  } else {
    for (std::size_t i = 0; i < points.size(); ++i) looks[i] = {glm::dvec3(1.0), points[i].normal};
  }
}

}  // namespace texgen::surfaces::render_detail
