#pragma once
/// \file
/// Peak memory of synthesising over a surface and baking it into the atlas, estimated before
/// anything big is allocated (for --max-memory); docs/reliability.md compares it with
/// measured peaks.

#include "texgen/surfaces/mesh/surface_mesh.hpp"
#include "texgen/synthesis/exemplar/exemplar.hpp"
#include "texgen/synthesis/surface/synthesize_surface.hpp"

namespace texgen::synthesis {

/// Conservative peak bytes of synthesize_surface() on `mesh` (finest_surface_vertices() and
/// the coarser levels, at most options.max_vertices) and baking a `map_size`² atlas
/// (surfaces::textured_mesh_peak_bytes), program included.
long double surface_run_peak_bytes(const Exemplar& exemplar, const surfaces::SurfaceMesh& mesh,
                                   const SurfaceOptions& options, int map_size);

}  // namespace texgen::synthesis
