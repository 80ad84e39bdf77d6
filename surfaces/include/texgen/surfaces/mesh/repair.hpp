#pragma once
/// \file
/// Repair: weld duplicate vertices, drop degenerate and duplicate faces and unused vertices,
/// and rebuild a compact mesh. Refuses meshes it cannot repair safely.

#include <cstddef>

#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces {

struct RepairOptions {
  /// Vertices closer than this fraction of the bounding-box diagonal are welded; 0 (default)
  /// welds only bit-identical positions. Range [0, 0.01].
  double weld_tolerance = 0.0;
  bool drop_degenerate_faces = true;  ///< zero area or repeated vertex (after welding)
  bool drop_duplicate_faces = true;   ///< same vertex set as an earlier face
};

/// What repair() did.
struct RepairReport {
  std::size_t welded_vertices = 0;  ///< vertices merged into another
  std::size_t removed_degenerate_faces = 0;
  std::size_t removed_duplicate_faces = 0;
  std::size_t removed_unreferenced_vertices = 0;
  /// Faces still refused by OpenMesh after repair (kept on copies of their vertices).
  std::size_t non_manifold_faces = 0;
  std::size_t vertices_before = 0, faces_before = 0;
  std::size_t vertices_after = 0, faces_after = 0;

  bool changed() const {
    return welded_vertices + removed_degenerate_faces + removed_duplicate_faces +
               removed_unreferenced_vertices >
           0;
  }
};

/// Repairs `mesh` in place; uvs stay on their corners, so seams survive welding.
/// Throws core::Error (subject: the mesh source) when a coordinate is NaN/infinite, the
/// options are out of range, or nothing would be left.
RepairReport repair(SurfaceMesh& mesh, const RepairOptions& options = {});

}  // namespace texgen::surfaces
