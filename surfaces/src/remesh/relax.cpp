// Tangential relaxation and projection back onto the original surface.

#include <cmath>
#include <vector>

#include <glm/vec3.hpp>

#include "remesh/operations.hpp"

namespace texgen::surfaces::remesh_detail {

void relax_and_project(TriMesh& mesh, const SurfaceLocator& surface) {
  std::vector<TriMesh::VertexHandle> moving;
  std::vector<glm::dvec3> targets;
  moving.reserve(mesh.n_vertices());
  targets.reserve(mesh.n_vertices());
  for (const auto vh : mesh.vertices()) {
    if (mesh.is_boundary(vh) || mesh.is_isolated(vh)) continue;
    const TriMesh::Point& p = mesh.point(vh);
    // One-ring: area-weighted centroid of the faces, and the area-weighted normal.
    TriMesh::Point weighted(0.0, 0.0, 0.0);
    TriMesh::Point normal(0.0, 0.0, 0.0);
    double area = 0.0;
    for (const auto fh : mesh.vf_range(vh)) {
      TriMesh::Point corners[3];
      int k = 0;
      for (const auto fv : mesh.fv_range(fh)) corners[k++] = mesh.point(fv);
      const TriMesh::Point n = OpenMesh::cross(corners[1] - corners[0], corners[2] - corners[0]);
      const double a = 0.5 * n.norm();
      weighted += (corners[0] + corners[1] + corners[2]) * (a / 3.0);
      normal += n;
      area += a;
    }
    const double nlen = normal.norm();
    if (!(area > 0.0) || !(nlen > 0.0)) continue;  // degenerate one-ring: leave it
    const TriMesh::Point n = normal / nlen;
    TriMesh::Point move = weighted / area - p;
    move -= n * OpenMesh::dot(n, move);  // stay in the tangent plane
    const TriMesh::Point q = p + move;
    moving.push_back(vh);
    targets.emplace_back(q[0], q[1], q[2]);
  }
  std::vector<SurfacePoint> projected(targets.size());
  surface.closest(targets, projected);
  for (std::size_t i = 0; i < moving.size(); ++i) {
    const glm::dvec3& x = projected[i].point;
    mesh.set_point(moving[i], TriMesh::Point(x.x, x.y, x.z));
  }
}

}  // namespace texgen::surfaces::remesh_detail
