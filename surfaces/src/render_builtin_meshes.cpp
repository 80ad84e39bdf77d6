// The preview's built-in meshes: an accurate sphere and a unit-uv plane.

#include <glm/geometric.hpp>

#include "texgen/surfaces/mesh_generators.hpp"
#include "texgen/surfaces/preview_scene.hpp"

namespace texgen::surfaces {

SurfaceMesh preview_sphere_mesh() {
  RawMesh raw = make_uv_sphere(192, 384, 1.0);
  // Poles from z to y, the seam (u = 0, at +x) to -z: (x, y, z) -> (-y, z, -x), a rotation.
  for (glm::dvec3& p : raw.positions) p = {-p.y, p.z, -p.x};
  raw.source = "sphere";
  SurfaceMesh sphere = build_surface_mesh(raw);
  for (const auto vh : sphere.mesh.vertices()) {
    const auto& p = sphere.mesh.point(vh);
    sphere.mesh.set_normal(vh, p / p.norm());
  }
  return sphere;
}

SurfaceMesh preview_plane_mesh() {
  RawMesh raw;
  raw.source = "plane";
  raw.add_vertex({-1.0, -1.0, 0.0});
  raw.add_vertex({1.0, -1.0, 0.0});
  raw.add_vertex({1.0, 1.0, 0.0});
  raw.add_vertex({-1.0, 1.0, 0.0});
  const std::uint32_t quad[4] = {0, 1, 2, 3};
  const glm::dvec2 uvs[4] = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}};
  raw.add_face(quad, uvs);
  return build_surface_mesh(raw);
}

}  // namespace texgen::surfaces
