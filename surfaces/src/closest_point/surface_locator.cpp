#include "texgen/surfaces/closest_point/surface_locator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>

#include "texgen/core/error.hpp"
#include "texgen/surfaces/closest_point/point_triangle.hpp"

namespace texgen::surfaces {

namespace {

constexpr const char* kWhat = "surface locator";
constexpr std::size_t kNoFace = std::numeric_limits<std::size_t>::max();
constexpr double kFloatEpsilon = static_cast<double>(std::numeric_limits<float>::epsilon());
constexpr double kFloatMin = static_cast<double>(std::numeric_limits<float>::min());

bool finite(const glm::dvec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

double max_abs(const glm::dvec3& p) {
  return std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
}

void on_embree_error(void* user, RTCError code, const char* message) {
  auto* first = static_cast<std::string*>(user);
  if (first->empty()) {
    *first = "Embree error " + std::to_string(static_cast<int>(code)) + ": " +
             (message != nullptr ? message : "");
  }
}

}  // namespace

struct SurfaceLocator::Impl {
  std::vector<glm::dvec3> points;  // every vertex of the mesh, by OpenMesh index
  // Corners per OpenMesh face index; faces that were deleted keep kNoFace corners.
  std::vector<std::array<std::size_t, 3>> corners;
  std::vector<std::size_t> prim_face;  // Embree primitive -> face index
  double scale = 0.0;                  // largest |coordinate| of the indexed vertices
  std::string embree_error;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;

  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
    if (device != nullptr) rtcReleaseDevice(device);
  }
};

namespace {

/// What one point query carries through Embree's callbacks.
struct Query {
  const std::vector<glm::dvec3>* points = nullptr;
  const std::vector<std::array<std::size_t, 3>>* corners = nullptr;
  const std::vector<std::size_t>* prim_face = nullptr;
  glm::dvec3 p{0.0};
  double slack = 0.0;  // absolute widening of the float search radius, object units
  double best_d2 = std::numeric_limits<double>::infinity();
  std::size_t best_face = kNoFace;
  TrianglePoint best;
};

/// Exact distance to one candidate triangle; shrinks the search sphere to what can still
/// win. The sphere is widened by more than Embree's float rounding (of the query point, of
/// the box bounds and of the box distance), so no face closer in double is ever culled and
/// exact ties are all visited.
bool visit(RTCPointQueryFunctionArguments* args) {
  auto& q = *static_cast<Query*>(args->userPtr);
  const std::size_t face = (*q.prim_face)[args->primID];
  const auto& c = (*q.corners)[face];
  const auto& pts = *q.points;
  const TrianglePoint tp = closest_point_on_triangle(q.p, pts[c[0]], pts[c[1]], pts[c[2]]);
  const glm::dvec3 d = tp.point - q.p;
  const double d2 = glm::dot(d, d);
  if (d2 < q.best_d2 || (d2 == q.best_d2 && face < q.best_face)) {
    q.best_d2 = d2;
    q.best_face = face;
    q.best = tp;
    const double radius = std::sqrt(d2) * (1.0 + 64.0 * kFloatEpsilon) + q.slack;
    const auto r = static_cast<float>(radius);
    if (r < args->query->radius) {
      args->query->radius = r;
      return true;
    }
  }
  return false;
}

}  // namespace

SurfaceLocator::SurfaceLocator(const TriMesh& mesh) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.points.resize(mesh.n_vertices());
  for (const auto vh : mesh.all_vertices()) {
    const auto& p = mesh.point(vh);
    m.points[static_cast<std::size_t>(vh.idx())] = glm::dvec3(p[0], p[1], p[2]);
  }
  m.corners.assign(mesh.n_faces(), {kNoFace, kNoFace, kNoFace});
  for (const auto fh : mesh.faces()) {  // skips deleted faces
    std::array<std::size_t, 3> c{};
    int k = 0;
    for (const auto vh : mesh.fv_range(fh)) {
      if (k < 3) c[static_cast<std::size_t>(k)] = static_cast<std::size_t>(vh.idx());
      ++k;
    }
    if (k != 3) {
      throw core::Error(kWhat, "face " + std::to_string(fh.idx()) + " has " + std::to_string(k) +
                                   " corners, not 3");
    }
    for (const std::size_t v : c) {
      if (!finite(m.points[v])) {
        throw core::Error(kWhat, "vertex " + std::to_string(v) + " is not finite");
      }
      m.scale = std::max(m.scale, max_abs(m.points[v]));
    }
    m.corners[static_cast<std::size_t>(fh.idx())] = c;
    m.prim_face.push_back(static_cast<std::size_t>(fh.idx()));
  }
  if (m.prim_face.empty()) throw core::Error(kWhat, "the mesh has no faces");

  m.device = rtcNewDevice("verbose=0");
  if (m.device == nullptr) throw core::Error(kWhat, "cannot create the Embree device");
  rtcSetDeviceErrorFunction(m.device, on_embree_error, &m.embree_error);
  m.scene = rtcNewScene(m.device);
  rtcSetSceneBuildQuality(m.scene, RTC_BUILD_QUALITY_MEDIUM);
  RTCGeometry geometry = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.points.size()));
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(unsigned), m.prim_face.size()));
  if (vertices == nullptr || indices == nullptr) {
    rtcReleaseGeometry(geometry);
    throw core::Error(
        kWhat, m.embree_error.empty() ? "Embree could not allocate the geometry" : m.embree_error);
  }
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    // Unused vertices may hold anything; Embree only reads the indexed ones.
    const glm::dvec3& p = finite(m.points[i]) ? m.points[i] : glm::dvec3(0.0);
    for (int k = 0; k < 3; ++k)
      vertices[3 * i + static_cast<std::size_t>(k)] = static_cast<float>(p[k]);
  }
  for (std::size_t t = 0; t < m.prim_face.size(); ++t) {
    const auto& c = m.corners[m.prim_face[t]];
    for (std::size_t k = 0; k < 3; ++k) indices[3 * t + k] = static_cast<unsigned>(c[k]);
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(m.scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(m.scene);
  if (!m.embree_error.empty()) throw core::Error(kWhat, m.embree_error);
}

SurfaceLocator::~SurfaceLocator() = default;
SurfaceLocator::SurfaceLocator(SurfaceLocator&&) noexcept = default;
SurfaceLocator& SurfaceLocator::operator=(SurfaceLocator&&) noexcept = default;

SurfacePoint SurfaceLocator::closest(const glm::dvec3& p) const {
  if (!finite(p)) throw core::Error(kWhat, "query point is not finite");
  const Impl& m = *impl_;
  Query q;
  q.points = &m.points;
  q.corners = &m.corners;
  q.prim_face = &m.prim_face;
  q.p = p;
  // float rounding of coordinates (query and mesh) and of box distances
  q.slack = 64.0 * kFloatEpsilon * (m.scale + max_abs(p)) + 64.0 * kFloatMin;
  RTCPointQuery query{};
  query.x = static_cast<float>(p.x);
  query.y = static_cast<float>(p.y);
  query.z = static_cast<float>(p.z);
  query.time = 0.0f;
  query.radius = std::numeric_limits<float>::infinity();
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(m.scene, &query, &context, visit, &q);
  if (q.best_face == kNoFace) {
    // Embree culls nothing at an infinite radius; this is only reached if it failed.
    throw core::Error(kWhat, "no face found for a query point");
  }
  SurfacePoint out;
  out.face = q.best_face;
  out.barycentric = q.best.barycentric;
  out.point = q.best.point;
  out.distance = std::sqrt(q.best_d2);
  return out;
}

void SurfaceLocator::closest(std::span<const glm::dvec3> points,
                             std::span<SurfacePoint> out) const {
  if (points.size() != out.size()) {
    throw core::Error(kWhat, std::to_string(points.size()) + " query points but room for " +
                                 std::to_string(out.size()) + " results");
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 256),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i) {
                        out[i] = closest(points[i]);
                      }
                    });
}

std::array<std::size_t, 3> SurfaceLocator::face_vertices(std::size_t face) const {
  const Impl& m = *impl_;
  if (face >= m.corners.size() || m.corners[face][0] == kNoFace) {
    throw core::Error(kWhat, "face " + std::to_string(face) + " is not indexed");
  }
  return m.corners[face];
}

std::size_t SurfaceLocator::triangle_count() const {
  return impl_->prim_face.size();
}

}  // namespace texgen::surfaces
