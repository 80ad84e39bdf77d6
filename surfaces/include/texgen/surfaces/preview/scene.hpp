#pragma once
/// \file
/// A mesh prepared for the preview renderer: an Embree 3 BVH over float vertices plus
/// per-triangle corner data (double positions, vertex normals, uvs, uv tangents) that the
/// shader reads by primitive id. Displaced meshes come pre-tessellated (by `texgen mesh`).

#include <cstddef>
#include <memory>

#include <glm/vec3.hpp>

#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces {

namespace render_detail {
struct SceneData;
}

/// Immutable once built; rendering from several threads at once is safe.
class PreviewScene {
 public:
  /// Builds the scene from the non-deleted faces of `mesh` (vertex normals are used for
  /// smooth shading and recomputed if OpenMesh's are missing; uvs when `mesh.has_uvs`).
  /// The BVH build quality is high below 1M triangles, medium above. Throws core::Error
  /// for a mesh without faces, non-finite coordinates, or an Embree failure (its message).
  explicit PreviewScene(const SurfaceMesh& mesh);
  ~PreviewScene();
  PreviewScene(PreviewScene&&) noexcept;
  PreviewScene& operator=(PreviewScene&&) noexcept;

  std::size_t triangle_count() const;
  bool has_uvs() const;
  glm::dvec3 bounds_min() const;  ///< object units
  glm::dvec3 bounds_max() const;
  /// Centre and radius of the bounding box's circumsphere (radius > 0 even for a point).
  glm::dvec3 bounding_center() const;
  double bounding_radius() const;

  /// True when `point` is enclosed by the mesh: every one of 6 axis rays from it hits a
  /// back face first. Used to refuse lights placed inside a closed mesh.
  bool encloses(const glm::dvec3& point) const;

  const render_detail::SceneData& data() const { return *data_; }

 private:
  std::unique_ptr<render_detail::SceneData> data_;
};

/// The built-in preview sphere: radius 1 at the origin, poles on y, 192 x 384 bands with
/// exact (radial) vertex normals so shading matches the analytic sphere closely; the uv seam
/// (u = 0) faces -z, away from a camera on +z.
SurfaceMesh preview_sphere_mesh();

/// The preview sphere tessellated only as finely as a view `pixels_across` pixels wide
/// needs (>= 1): the polygonal silhouette stays within 0.1 pixel of the true circle when the
/// sphere spans the whole view. 512 px gives 57 x 114 bands instead of 192 x 384.
SurfaceMesh preview_sphere_mesh_for_view(int pixels_across);

/// The built-in preview plane: the square [-1, 1]^2 in z = 0 facing +z, uv (0,0) at
/// (-1,-1) and (1,1) at (1,1), as two triangles.
SurfaceMesh preview_plane_mesh();

}  // namespace texgen::surfaces
