#pragma once
/// \file
/// The triangle mesh every surface algorithm works on: OpenMesh with double-precision points
/// (welding, areas and baking need more than float's 7 digits on scanned meshes), vertex
/// normals, per-halfedge texture coordinates (UV seams live on halfedges) and status flags
/// so faces can be deleted and garbage-collected.

#include <cstddef>
#include <string>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include "texgen/surfaces/mesh/raw_mesh.hpp"

namespace texgen::surfaces {

/// OpenMesh traits: double points/normals, halfedge uvs, status everywhere.
struct SurfaceTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  using TexCoord2D = OpenMesh::Vec2d;
  VertexAttributes(OpenMesh::Attributes::Normal | OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge | OpenMesh::Attributes::TexCoord2D |
                     OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Normal | OpenMesh::Attributes::Status);
};

/// The halfedge triangle mesh. A halfedge's texcoord2D is the uv of the corner at its
/// to-vertex inside its face (OpenMesh's convention).
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<SurfaceTraits>;

/// What building a TriMesh from a RawMesh had to change.
struct BuildReport {
  std::size_t input_polygons = 0;  ///< faces in the RawMesh
  std::size_t triangles = 0;       ///< triangles added to the TriMesh
  /// Triangles OpenMesh's add_face refused (a third face on an edge, a face against an
  /// edge's orientation, ...). They are kept, on their own copies of their vertices, so no
  /// geometry is lost; inspection reports them as non-manifold faces.
  std::size_t non_manifold_faces = 0;
  /// Polygons (or triangles of them) that repeat a vertex index and were left out.
  std::size_t dropped_repeated_vertex_faces = 0;
};

/// A TriMesh plus what is known about where it came from.
struct SurfaceMesh {
  TriMesh mesh;
  std::string source;                ///< file path or generator name
  std::string format = "generated";  ///< see RawMesh::format
  bool has_uvs = false;              ///< halfedge texcoords hold real uvs
  BuildReport build;
};

/// Triangulates `raw` into a TriMesh and computes vertex normals. Polygons are ear-clipped
/// (n - 2 triangles each, every corner keeping its uv), choosing diagonals that are not
/// already edges of the mesh. Vertices keep their indices (unreferenced ones stay, isolated).
/// Does not check coordinates: import_mesh() refuses non-finite ones before calling this.
SurfaceMesh build_surface_mesh(const RawMesh& raw);

/// The triangles of `mesh` as a RawMesh (uvs from the halfedges when `mesh.has_uvs`).
/// Deleted faces are skipped; vertex indices are OpenMesh's.
RawMesh to_raw_mesh(const SurfaceMesh& mesh);

}  // namespace texgen::surfaces
