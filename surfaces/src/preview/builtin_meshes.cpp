// The preview's built-in meshes: an accurate sphere and a unit-uv plane.

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

#include "texgen/surfaces/mesh/generators.hpp"
#include "texgen/surfaces/preview/scene.hpp"

namespace texgen::surfaces {

namespace {

SurfaceMesh radial_sphere(std::size_t rings, std::size_t segments) {
  RawMesh raw = make_uv_sphere(rings, segments, 1.0);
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

}  // namespace

SurfaceMesh preview_sphere_mesh() {
  return radial_sphere(192, 384);
}

SurfaceMesh preview_sphere_mesh_for_view(int pixels_across) {
  // Sagitta of one of n segments of a circle of radius r: r (1 - cos(pi / n)) <= 0.1 px.
  constexpr double kMaxSilhouetteError = 0.1;
  const double radius = 0.5 * std::max(pixels_across, 1);
  const double ratio = std::max(1.0 - kMaxSilhouetteError / radius, -1.0);
  const double pi = 3.14159265358979323846;
  const auto segments =
      static_cast<std::size_t>(std::clamp(std::ceil(pi / std::acos(ratio)), 8.0, 384.0));
  const std::size_t even = segments + segments % 2;
  return radial_sphere(even / 2, even);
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
