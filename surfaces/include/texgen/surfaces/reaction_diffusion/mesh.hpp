#pragma once
/// \file
/// Reaction-diffusion grown on a mesh's surface (Turk 1991): the surface is remeshed to
/// about `edges_per_wavelength` edges per predicted wavelength (refining a coarse input,
/// coarsening a needlessly fine one), diffused by the cotangent Laplacian of its intrinsic
/// Delaunay triangulation with mixed-Voronoi mass, and sampled back on the original surface
/// (closest point on the simulation mesh, interpolated).

#include <memory>

#include "texgen/core/field.hpp"
#include "texgen/surfaces/laplacian/laplacian.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"
#include "texgen/surfaces/reaction_diffusion/pattern.hpp"
#include "texgen/surfaces/remesh/remesh.hpp"

namespace texgen::surfaces::rd {

/// A pattern grown on a simulation mesh.
struct MeshPattern {
  TriMesh simulation;               ///< the simulation mesh, object units
  GrownPattern pattern;             ///< per simulation vertex
  double pattern_per_object = 1.0;  ///< pattern units per object unit
  double target_edge = 0.0;         ///< object units
  RemeshReport remesh;
  LaplacianReport laplacian;
  /// Input/simulation vertex counts, λ (pattern and object units), edges per λ asked and
  /// measured (λ over the mean edge), the remesh and Laplacian reports and the growth.
  nlohmann::json to_json() const;
};

/// Grows `system` on `mesh`, whose largest bounding-box extent spans `system.domain` pattern
/// units. Throws core::Error when the mesh is too small to hold one wavelength (its area is
/// below one spot's, 1.155·λ²), when the simulation mesh would need too many vertices, or
/// when growth fails (see grow_pattern).
MeshPattern grow_on_mesh(const SurfaceMesh& mesh, const System& system, int threads,
                         core::Progress& progress);

/// The field of a mesh pattern on any surface near the simulation mesh (the original one):
/// each sample's closest point on the simulation mesh, t interpolated there; colour from the
/// ramp, height = amplitude · (2t - 1) in object units (amplitude = height_amplitude per
/// unit of the largest extent), its gradient from interpolated vertex gradients.
std::unique_ptr<core::Field> make_mesh_field(const MeshPattern& grown, const System& system,
                                             double largest_extent);

}  // namespace texgen::surfaces::rd
