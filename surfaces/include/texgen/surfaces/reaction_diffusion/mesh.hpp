#pragma once
/// \file
/// Reaction-diffusion grown on a mesh's surface (Turk 1991): the surface is remeshed to
/// about `edges_per_wavelength` edges per predicted wavelength (refining a coarse input,
/// coarsening a needlessly fine one), diffused by the cotangent Laplacian of its intrinsic
/// Delaunay triangulation with mixed-Voronoi mass, and sampled back on the original surface
/// (closest point on the simulation mesh, interpolated).

#include <memory>
#include <vector>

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
  /// With anisotropy > 1: the direction field's report (surfaces/direction_field); else null.
  nlohmann::json direction;
  /// Input/simulation vertex counts, λ (pattern and object units), edges per λ asked and
  /// measured (λ over the mean edge), the remesh and Laplacian reports and the growth.
  nlohmann::json to_json() const;
};

/// The diffusion operator of a simulation mesh in pattern units (its coordinates times
/// `pattern_per_object`): the intrinsic-Delaunay cotan stiffness (scale-free), the
/// mixed-Voronoi mass times pattern_per_object² (a vertex without area gets mass 1 and an
/// empty row: it does not diffuse), λmax estimated by power iteration. `report` (may be null)
/// receives the Laplacian's report.
DiffusionOperator mesh_diffusion_operator(const TriMesh& simulation, double pattern_per_object,
                                          LaplacianReport* report = nullptr);

/// mesh_diffusion_operator() with the diffusion tensor `system.anisotropy` along a line
/// field following `system.direction` (1 across it): the linear-FEM anisotropic stiffness
/// (laplacian/anisotropic_laplacian.hpp). The pattern stretches by sqrt(anisotropy) along
/// the field; the wavelength across it is the isotropic one, so the simulation mesh is as
/// fine as without anisotropy. `field_report` (may be null) receives the field's report.
DiffusionOperator anisotropic_mesh_operator(const TriMesh& simulation, double pattern_per_object,
                                            const System& system, LaplacianReport* report,
                                            nlohmann::json* field_report);

/// |H| per vertex (1 / object units): half the length of the cotan Laplacian of the
/// positions (the mean-curvature normal's), 0 where a vertex has no area. Curvature-varying
/// parameters read it (variation.hpp).
std::vector<double> mean_curvature_magnitude(const TriMesh& mesh);

/// The simulation mesh's vertex positions in pattern units, by vertex index.
std::vector<Eigen::Vector3d> pattern_positions(const TriMesh& simulation,
                                               double pattern_per_object);

/// Vertices of the simulation mesh grow_on_mesh() would build for `system` on `mesh`
/// (estimated_remesh_vertices() at the target edge λ / edges_per_wavelength).
double planned_simulation_vertices(const SurfaceMesh& mesh, const System& system);

/// Grows `system` on `mesh`, whose largest bounding-box extent spans `system.domain` pattern
/// units. Throws core::Error when the mesh is too small to hold one wavelength (its area is
/// below one spot's, 1.155·λ²), when the simulation mesh would need too many vertices, or
/// when growth fails (see grow_pattern).
MeshPattern grow_on_mesh(const SurfaceMesh& mesh, const System& system, int threads,
                         core::Progress& progress);

/// Number of connected regions (through the simulation mesh's edges) of vertices whose t is
/// above `level`: the spot count of a spot pattern.
int count_mesh_regions(const MeshPattern& grown, float level);

/// The spot count linear theory predicts for a pattern: the simulation mesh's area over one
/// hexagonal spot's, 1.1547·λ² (both in pattern units).
double predicted_spot_count(const MeshPattern& grown);

/// The field of a mesh pattern on any surface near the simulation mesh (the original one):
/// each sample's closest point on the simulation mesh, t interpolated there; colour from the
/// ramp, height = amplitude · (2t - 1) in object units (amplitude = height_amplitude per
/// unit of the largest extent), its gradient from interpolated vertex gradients.
std::unique_ptr<core::Field> make_mesh_field(const MeshPattern& grown, const System& system,
                                             double largest_extent);

}  // namespace texgen::surfaces::rd
