#pragma once
/// \file
/// Peak memory of `texgen rd` runs, estimated before anything big is allocated (for
/// --max-memory). docs/reliability.md compares the estimates with measured peaks.

#include "texgen/surfaces/mesh/surface_mesh.hpp"
#include "texgen/surfaces/reaction_diffusion/system.hpp"

namespace texgen::surfaces::rd {

/// Conservative peak bytes of growing `system` on the periodic grid (planned_grid_cells()²
/// cells: state, operator, stepping buffers, and the Cholesky factor whenever the scheme may
/// be IMEX) and baking and writing a `size`² texture set, program included.
long double grid_run_peak_bytes(const System& system, int size);

/// Conservative peak bytes of growing `system` on `mesh` (planned_simulation_vertices(),
/// at most the remesher's 2,000,000) and baking it into the mesh's `size`² atlas
/// (surfaces::textured_mesh_peak_bytes), program included.
long double mesh_run_peak_bytes(const SurfaceMesh& mesh, const System& system, int size);

}  // namespace texgen::surfaces::rd
