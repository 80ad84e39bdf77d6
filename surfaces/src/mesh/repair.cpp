#include "texgen/surfaces/mesh/repair.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "mesh/face_geometry.hpp"
#include "mesh/vertex_weld.hpp"
#include "texgen/core/error.hpp"

namespace texgen::surfaces {

namespace {

void check_options(const SurfaceMesh& mesh, const RepairOptions& options) {
  if (!(options.weld_tolerance >= 0.0 && options.weld_tolerance <= 0.01)) {
    throw core::Error(mesh.source, "weld tolerance " + std::to_string(options.weld_tolerance) +
                                       " is outside [0, 0.01] (a fraction of the bounding-box "
                                       "diagonal; 0 welds identical positions only)");
  }
}

void check_finite(const RawMesh& raw) {
  for (std::size_t i = 0; i < raw.positions.size(); ++i) {
    const glm::dvec3& p = raw.positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      throw core::Error(raw.source, "cannot repair: vertex " + std::to_string(i) +
                                        " (0-based) has a non-finite coordinate, so welding and "
                                        "areas are meaningless; fix the file first");
    }
  }
}

double bbox_diagonal(const RawMesh& raw) {
  if (raw.positions.empty()) return 0.0;
  glm::dvec3 lo = raw.positions.front();
  glm::dvec3 hi = lo;
  for (const glm::dvec3& p : raw.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return glm::length(hi - lo);
}

}  // namespace

RepairReport repair(SurfaceMesh& mesh, const RepairOptions& options) {
  check_options(mesh, options);
  const RawMesh raw = to_raw_mesh(mesh);
  check_finite(raw);
  RepairReport report;
  report.vertices_before = raw.positions.size();
  report.faces_before = raw.face_count();

  const std::vector<std::uint32_t> weld =
      detail::weld_map(raw.positions, options.weld_tolerance * bbox_diagonal(raw));
  std::vector<bool> referenced(raw.positions.size(), false);
  for (const std::uint32_t v : raw.corner_vertices) referenced[v] = true;
  for (std::size_t i = 0; i < weld.size(); ++i) {
    if (referenced[i] && weld[i] != i) ++report.welded_vertices;
  }

  // Keep the triangles that survive welding, in their order.
  RawMesh kept;
  kept.source = raw.source;
  kept.format = raw.format;
  std::set<std::array<std::uint32_t, 3>> seen;
  std::vector<std::uint32_t> new_index(raw.positions.size(), 0);
  std::vector<bool> placed(raw.positions.size(), false);
  for (std::size_t f = 0; f < raw.face_count(); ++f) {
    const auto face = raw.face(f);
    std::array<std::uint32_t, 3> v{weld[face[0]], weld[face[1]], weld[face[2]]};
    const bool repeated = v[0] == v[1] || v[1] == v[2] || v[0] == v[2];
    const std::array<glm::dvec3, 3> p{raw.positions[v[0]], raw.positions[v[1]],
                                      raw.positions[v[2]]};
    // A repeated vertex cannot be held by the TriMesh at all, whatever the options say.
    if (repeated || (options.drop_degenerate_faces && detail::has_zero_area(p))) {
      ++report.removed_degenerate_faces;
      continue;
    }
    std::array<std::uint32_t, 3> key = v;
    std::sort(key.begin(), key.end());
    if (options.drop_duplicate_faces && !seen.insert(key).second) {
      ++report.removed_duplicate_faces;
      continue;
    }
    for (std::uint32_t& vertex : v) {
      if (!placed[vertex]) {
        placed[vertex] = true;
        new_index[vertex] = kept.add_vertex(raw.positions[vertex]);
      }
      vertex = new_index[vertex];
    }
    if (mesh.has_uvs) {
      kept.add_face(v, raw.face_uvs(f));
    } else {
      kept.add_face(v);
    }
  }
  if (kept.face_count() == 0) {
    throw core::Error(mesh.source, "nothing would be left after repair: all " +
                                       std::to_string(report.faces_before) +
                                       " faces are degenerate or duplicates");
  }

  // Rebuilding gives a compact mesh (what delete_face + garbage_collection would leave)
  // whose vertices can be merged, which OpenMesh cannot do in place.
  SurfaceMesh rebuilt = build_surface_mesh(kept);
  rebuilt.has_uvs = mesh.has_uvs;
  report.non_manifold_faces = rebuilt.build.non_manifold_faces;
  report.vertices_after = rebuilt.mesh.n_vertices();
  report.faces_after = rebuilt.mesh.n_faces();
  report.removed_unreferenced_vertices =
      report.vertices_before - kept.positions.size() - report.welded_vertices;
  mesh = std::move(rebuilt);
  return report;
}

}  // namespace texgen::surfaces
