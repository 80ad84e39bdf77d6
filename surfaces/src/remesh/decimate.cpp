// The coarse first pass for meshes much finer than the target: quadric decimation.

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include "remesh/operations.hpp"

namespace texgen::surfaces::remesh_detail {

std::size_t decimate_to(TriMesh& mesh, std::size_t target_vertices) {
  mesh.update_face_normals();
  // Locked vertices never move: the boundary keeps its shape (and its vertices).
  for (const auto vh : mesh.vertices()) {
    if (mesh.is_boundary(vh)) mesh.status(vh).set_locked(true);
  }
  {
    OpenMesh::Decimater::DecimaterT<TriMesh> decimater(mesh);
    OpenMesh::Decimater::ModQuadricT<TriMesh>::Handle quadric;
    OpenMesh::Decimater::ModNormalFlippingT<TriMesh>::Handle flipping;
    decimater.add(quadric);
    decimater.add(flipping);
    decimater.module(quadric).unset_max_err();
    decimater.initialize();
    decimater.decimate_to(target_vertices);
  }
  for (const auto vh : mesh.vertices()) mesh.status(vh).set_locked(false);
  mesh.garbage_collection();
  return mesh.n_vertices();
}

}  // namespace texgen::surfaces::remesh_detail
