#pragma once
/// \file
/// Closest-point queries on a triangle mesh: which face, where on it (barycentric
/// coordinates) and how far. Embree's BVH (in float) finds the candidate faces; the distance
/// to each is exact in double (point_triangle.hpp), so results do not depend on Embree's
/// precision, on the traversal order or on the thread count.

#include <array>
#include <cstddef>
#include <memory>
#include <span>

#include <glm/vec3.hpp>

#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces {

/// The point of a surface closest to a query point.
struct SurfacePoint {
  /// Face index in the TriMesh the locator was built from (OpenMesh's idx()).
  std::size_t face = 0;
  /// Weights of SurfaceLocator::face_vertices(face), in that order: each in [0, 1],
  /// summing to 1.
  std::array<double, 3> barycentric{1.0, 0.0, 0.0};
  glm::dvec3 point{0.0};  ///< the closest point; object units
  double distance = 0.0;  ///< |query - point| >= 0; object units
};

/// A closest-point index over the triangles of a mesh. Keeps its own copy of the triangles
/// (double precision), so the mesh may change or go away afterwards. Queries are const and
/// thread-safe. Among faces at exactly the same distance the lowest face index wins.
class SurfaceLocator {
 public:
  /// Indexes the faces of `mesh` that are not deleted (deleted faces and isolated vertices
  /// are ignored). Throws core::Error when the mesh has no face, a coordinate is NaN or
  /// infinite, or Embree fails.
  explicit SurfaceLocator(const TriMesh& mesh);
  ~SurfaceLocator();
  SurfaceLocator(SurfaceLocator&&) noexcept;
  SurfaceLocator& operator=(SurfaceLocator&&) noexcept;
  SurfaceLocator(const SurfaceLocator&) = delete;
  SurfaceLocator& operator=(const SurfaceLocator&) = delete;

  /// The closest point of the surface to `p`. Throws core::Error when `p` is not finite.
  SurfacePoint closest(const glm::dvec3& p) const;

  /// closest() for every point, in parallel (TBB); out[i] is closest(points[i]) bit for bit
  /// whatever the thread count. Throws core::Error when the spans differ in size or a point
  /// is not finite.
  void closest(std::span<const glm::dvec3> points, std::span<SurfacePoint> out) const;

  /// Vertex indices (OpenMesh idx()) of face `face`'s corners in OpenMesh's face-vertex
  /// order, the order of SurfacePoint::barycentric. `face` must be an indexed face
  /// (as returned in SurfacePoint::face); throws core::Error otherwise.
  std::array<std::size_t, 3> face_vertices(std::size_t face) const;

  /// Number of triangles indexed (the mesh's faces that are not deleted).
  std::size_t triangle_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace texgen::surfaces
