#pragma once
// Thin wrappers over Embree's ray calls: coherent streams (rtcIntersect1M / rtcOccluded1M
// with RTC_INTERSECT_CONTEXT_FLAG_COHERENT) and single rays for set-up queries.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

#include <glm/vec3.hpp>

#include "preview/scene_data.hpp"

namespace texgen::surfaces::render_detail {

/// A ray as Embree wants it (float), from double origin/direction.
inline RTCRay make_ray(const glm::dvec3& origin, const glm::dvec3& direction, double tnear,
                       double tfar) {
  RTCRay ray{};
  ray.org_x = static_cast<float>(origin.x);
  ray.org_y = static_cast<float>(origin.y);
  ray.org_z = static_cast<float>(origin.z);
  ray.dir_x = static_cast<float>(direction.x);
  ray.dir_y = static_cast<float>(direction.y);
  ray.dir_z = static_cast<float>(direction.z);
  ray.tnear = static_cast<float>(tnear);
  ray.tfar = tfar >= static_cast<double>(std::numeric_limits<float>::max())
                 ? std::numeric_limits<float>::infinity()
                 : static_cast<float>(tfar);
  ray.mask = 0xFFFFFFFFu;
  ray.flags = 0;
  return ray;
}

inline RTCRayHit make_ray_hit(const glm::dvec3& origin, const glm::dvec3& direction) {
  RTCRayHit ray_hit{};
  ray_hit.ray = make_ray(origin, direction, 0.0, std::numeric_limits<double>::infinity());
  ray_hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  ray_hit.hit.primID = RTC_INVALID_GEOMETRY_ID;
  return ray_hit;
}

inline bool is_hit(const RTCRayHit& ray_hit) {
  return ray_hit.hit.geomID != RTC_INVALID_GEOMETRY_ID;
}

/// Kernel size of a stream: one 8x8 tile.
constexpr std::size_t kStreamSize = 64;

/// An intersect context flagged COHERENT, initialised once and reused for every stream a
/// worker traces (Embree only reads it).
class CoherentContext {
 public:
  CoherentContext() {
    rtcInitIntersectContext(&context_);
    context_.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  }
  RTCIntersectContext* get() { return &context_; }

 private:
  RTCIntersectContext context_;
};

/// Closest hits of a coherent stream, in place.
inline void intersect_coherent(const SceneData& data, CoherentContext& context,
                               std::span<RTCRayHit> rays) {
  if (rays.empty()) return;
  rtcIntersect1M(data.scene, context.get(), rays.data(), static_cast<unsigned>(rays.size()),
                 sizeof(RTCRayHit));
}

/// Occlusion of a stream, in place: an occluded ray gets tfar = -inf.
inline void occluded_coherent(const SceneData& data, CoherentContext& context,
                              std::span<RTCRay> rays) {
  if (rays.empty()) return;
  rtcOccluded1M(data.scene, context.get(), rays.data(), static_cast<unsigned>(rays.size()),
                sizeof(RTCRay));
}

inline bool is_occluded(const RTCRay& ray) {
  return !(ray.tfar >= 0.0f);
}

struct ClosestHit {
  bool found = false;
  std::uint32_t triangle = 0;
  double distance = 0.0;
};

/// One incoherent query (set-up checks, not the render loop).
inline ClosestHit closest_hit(const SceneData& data, const glm::dvec3& origin,
                              const glm::dvec3& direction) {
  RTCRayHit ray_hit = make_ray_hit(origin, direction);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  rtcIntersect1(data.scene, &context, &ray_hit);
  if (!is_hit(ray_hit)) return {};
  return {true, ray_hit.hit.primID, static_cast<double>(ray_hit.ray.tfar)};
}

}  // namespace texgen::surfaces::render_detail
