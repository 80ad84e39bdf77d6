// PreviewScene: float copies of the mesh for Embree's BVH, double corner data for shading.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>

#include "preview/scene_data.hpp"
#include "preview/streams.hpp"
#include "texgen/core/error.hpp"
#include "texgen/surfaces/preview/scene.hpp"

namespace texgen::surfaces {

namespace render_detail {

SceneData::~SceneData() {
  if (scene != nullptr) rtcReleaseScene(scene);
  if (device != nullptr) rtcReleaseDevice(device);
}

void throw_if_embree_failed(SceneData& data, const std::string& what) {
  const RTCError code = rtcGetDeviceError(data.device);
  if (code == RTC_ERROR_NONE) return;
  std::lock_guard lock(data.errors.mutex);
  throw core::Error(what, "Embree error " + std::to_string(static_cast<int>(code)) + ": " +
                              (data.errors.last.empty() ? "no message" : data.errors.last));
}

}  // namespace render_detail

namespace {

using render_detail::SceneData;

void on_embree_error(void* user, RTCError code, const char* message) {
  (void)code;
  auto* errors = static_cast<render_detail::EmbreeErrors*>(user);
  std::lock_guard lock(errors->mutex);
  errors->last = message != nullptr ? message : "";
}

glm::dvec3 to_glm(const TriMesh::Point& p) {
  return {p[0], p[1], p[2]};
}

/// Copies the faces of `mesh` into per-corner arrays and `vertex_indices` (3 per triangle,
/// OpenMesh vertex indices, for the shared float vertex buffer).
void copy_triangles(const SurfaceMesh& surface, SceneData& data,
                    std::vector<unsigned>& vertex_indices) {
  const TriMesh& mesh = surface.mesh;
  data.has_uvs = surface.has_uvs;
  for (const auto fh : mesh.faces()) {
    if (mesh.status(fh).deleted()) continue;
    glm::dvec3 p[3];
    glm::dvec2 uv[3];
    glm::vec3 n[3];
    int k = 0;
    for (const auto heh : mesh.fh_range(fh)) {
      if (k == 3) break;
      const auto vh = mesh.to_vertex_handle(heh);
      vertex_indices.push_back(static_cast<unsigned>(vh.idx()));
      p[k] = to_glm(mesh.point(vh));
      const auto& normal = mesh.normal(vh);
      n[k] = glm::vec3(static_cast<float>(normal[0]), static_cast<float>(normal[1]),
                       static_cast<float>(normal[2]));
      const auto& t = mesh.texcoord2D(heh);
      uv[k] = surface.has_uvs ? glm::dvec2(t[0], t[1]) : glm::dvec2(0.0);
      ++k;
    }
    if (k != 3) {
      vertex_indices.resize(vertex_indices.size() - static_cast<std::size_t>(k));
      continue;
    }
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(p[c].x) || !std::isfinite(p[c].y) || !std::isfinite(p[c].z)) {
        throw core::Error(surface.source.empty() ? "preview mesh" : surface.source,
                          "has non-finite vertex coordinates");
      }
    }
    glm::dvec3 face_normal = glm::cross(p[1] - p[0], p[2] - p[0]);
    const double area2 = glm::length(face_normal);
    face_normal = area2 > 0.0 ? face_normal / area2 : glm::dvec3(0.0, 0.0, 1.0);
    for (int c = 0; c < 3; ++c) {
      const float length = glm::length(n[c]);
      // Missing or broken vertex normals fall back to the face's.
      n[c] = std::isfinite(length) && length > 1e-6f ? n[c] / length : glm::vec3(face_normal);
      data.corner_positions.push_back(p[c]);
      data.corner_normals.push_back(n[c]);
      data.corner_uvs.push_back(glm::vec2(uv[c]));
    }
    data.face_normals.push_back(face_normal);
    data.tangents.push_back(surface.has_uvs ? triangle_tangents(p, uv) : FaceTangents{});
  }
}

void build_bvh(SceneData& data, const TriMesh& mesh, const std::vector<unsigned>& vertex_indices,
               const std::string& what) {
  data.device = rtcNewDevice("verbose=0");
  if (data.device == nullptr) {
    throw core::Error(what, "cannot create the Embree device (error " +
                                std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");
  }
  rtcSetDeviceErrorFunction(data.device, on_embree_error, &data.errors);
  data.scene = rtcNewScene(data.device);
  const std::size_t triangles = data.face_normals.size();
  // Large meshes build faster at medium quality; small ones trace faster at high.
  constexpr std::size_t kHighQualityLimit = 1'000'000;
  rtcSetSceneBuildQuality(data.scene, triangles < kHighQualityLimit ? RTC_BUILD_QUALITY_HIGH
                                                                    : RTC_BUILD_QUALITY_MEDIUM);
  rtcSetSceneFlags(data.scene, RTC_SCENE_FLAG_ROBUST);  // watertight: no cracks on shared edges
  RTCGeometry geometry = rtcNewGeometry(data.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                               RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                               mesh.n_vertices()));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangles));
  if (vertices == nullptr || indices == nullptr) {
    rtcReleaseGeometry(geometry);
    render_detail::throw_if_embree_failed(data, what);
    throw core::Error(what, "Embree could not allocate the geometry buffers");
  }
  for (const auto vh : mesh.all_vertices()) {
    const auto& p = mesh.point(vh);
    const std::size_t i = static_cast<std::size_t>(vh.idx());
    for (int c = 0; c < 3; ++c)
      vertices[3 * i + static_cast<std::size_t>(c)] = static_cast<float>(p[c]);
  }
  std::copy(vertex_indices.begin(), vertex_indices.end(), indices);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(data.scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(data.scene);
  render_detail::throw_if_embree_failed(data, what);
}

}  // namespace

PreviewScene::PreviewScene(const SurfaceMesh& mesh) : data_(std::make_unique<SceneData>()) {
  const std::string what = mesh.source.empty() ? "preview mesh" : "preview mesh " + mesh.source;
  std::vector<unsigned> vertex_indices;
  copy_triangles(mesh, *data_, vertex_indices);
  if (data_->face_normals.empty()) {
    throw core::Error(what, "has no faces to render (an empty scene)");
  }
  data_->bounds_min = glm::dvec3(std::numeric_limits<double>::infinity());
  data_->bounds_max = -data_->bounds_min;
  for (const glm::dvec3& p : data_->corner_positions) {
    data_->bounds_min = glm::min(data_->bounds_min, p);
    data_->bounds_max = glm::max(data_->bounds_max, p);
  }
  data_->ray_offset = 1e-5 * std::max(bounding_radius(), 1e-30);
  build_bvh(*data_, mesh.mesh, vertex_indices, what);
}

PreviewScene::~PreviewScene() = default;
PreviewScene::PreviewScene(PreviewScene&&) noexcept = default;
PreviewScene& PreviewScene::operator=(PreviewScene&&) noexcept = default;

std::size_t PreviewScene::triangle_count() const {
  return data_->face_normals.size();
}
bool PreviewScene::has_uvs() const {
  return data_->has_uvs;
}
glm::dvec3 PreviewScene::bounds_min() const {
  return data_->bounds_min;
}
glm::dvec3 PreviewScene::bounds_max() const {
  return data_->bounds_max;
}
glm::dvec3 PreviewScene::bounding_center() const {
  return 0.5 * (data_->bounds_min + data_->bounds_max);
}
double PreviewScene::bounding_radius() const {
  const double radius = 0.5 * glm::length(data_->bounds_max - data_->bounds_min);
  return radius > 0.0 ? radius : 1e-3;
}

bool PreviewScene::encloses(const glm::dvec3& point) const {
  static constexpr double kAxes[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                         {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  for (const auto& axis : kAxes) {
    const glm::dvec3 direction(axis[0], axis[1], axis[2]);
    const render_detail::ClosestHit hit = render_detail::closest_hit(*data_, point, direction);
    if (!hit.found) return false;
    if (glm::dot(data_->face_normals[hit.triangle], direction) <= 0.0) return false;
  }
  return true;
}

}  // namespace texgen::surfaces
