#pragma once
// What the renderer keeps per scene: the Embree device and BVH, and per-triangle corner
// data read by primitive id (exact double positions, normals, uvs, uv tangents).

#include <embree3/rtcore.h>

#include <mutex>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "texgen/surfaces/mesh/tangent_frame.hpp"

namespace texgen::surfaces::render_detail {

/// Collects Embree's error messages (its error callback may run on any thread).
struct EmbreeErrors {
  std::mutex mutex;
  std::string last;
};

struct SceneData {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  EmbreeErrors errors;
  // Corner k of triangle t is element 3 t + k.
  std::vector<glm::dvec3> corner_positions;
  std::vector<glm::vec3> corner_normals;  ///< unit vertex normals
  std::vector<glm::vec2> corner_uvs;      ///< (0,0) when the mesh has no uvs
  std::vector<FaceTangents> tangents;     ///< per triangle
  std::vector<glm::dvec3> face_normals;   ///< unit geometric normal per triangle (CCW)
  glm::dvec3 bounds_min{0.0};
  glm::dvec3 bounds_max{0.0};
  bool has_uvs = false;
  /// Offset of secondary ray origins from the surface, object units (scene-size relative).
  double ray_offset = 1e-6;

  SceneData() = default;
  SceneData(const SceneData&) = delete;
  SceneData& operator=(const SceneData&) = delete;
  ~SceneData();
};

/// Throws core::Error with Embree's last message when the device reports an error.
void throw_if_embree_failed(SceneData& data, const std::string& what);

}  // namespace texgen::surfaces::render_detail
