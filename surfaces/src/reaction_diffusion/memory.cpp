// Peak-memory estimates of reaction-diffusion runs: per simulation cell or vertex, measured
// (docs/reliability.md), on top of the bake's own estimate.

#include "texgen/surfaces/reaction_diffusion/memory.hpp"

#include <algorithm>

#include "texgen/core/memory_budget.hpp"
#include "texgen/surfaces/reaction_diffusion/grid.hpp"
#include "texgen/surfaces/reaction_diffusion/mesh.hpp"
#include "texgen/surfaces/texturing/textured_mesh.hpp"

namespace texgen::surfaces::rd {

namespace {

/// Explicit stepping per grid cell: state, reaction constants, the operator's 5-7 entries,
/// the stepping buffers (measured: 163 bytes a cell between 121² and 483² cells).
constexpr long double kExplicitBytesPerCell = 256.0L;
/// IMEX per grid cell: the above plus the sparse Cholesky factor of (M D⁻¹ − dt L) for both
/// species (its fill grows like log n on a grid; measured below this at 360² cells).
constexpr long double kImexBytesPerCell = 1024.0L;
/// Per simulation vertex on a mesh: the remeshed OpenMesh copy, the cotangent operator, the
/// closest-point BVH the bake queries and the stepping buffers (or the Cholesky factor),
/// measured at about 800 bytes a vertex on the bunny.
constexpr long double kBytesPerSimulationVertex = 2048.0L;
/// The remesher's planned vertex count may be short of what it makes (39.6k planned for
/// 48.6k on the bunny).
constexpr long double kPlannedVertexMargin = 1.5L;
/// remesh_to_edge_length's default vertex cap.
constexpr long double kMaxSimulationVertices = 2'000'000.0L;

}  // namespace

long double grid_run_peak_bytes(const System& system, int size) {
  const long double cells = static_cast<long double>(planned_grid_cells(system));
  const long double per_cell =
      system.scheme == "explicit" ? kExplicitBytesPerCell : kImexBytesPerCell;
  return core::texture_set_peak_bytes(size, size) + per_cell * cells * cells;
}

long double mesh_run_peak_bytes(const SurfaceMesh& mesh, const System& system, int size) {
  const long double vertices = std::min(
      kMaxSimulationVertices,
      kPlannedVertexMargin * static_cast<long double>(planned_simulation_vertices(mesh, system)));
  return textured_mesh_peak_bytes(size, mesh.mesh.n_faces(), false, 0) +
         kBytesPerSimulationVertex * vertices;
}

}  // namespace texgen::surfaces::rd
