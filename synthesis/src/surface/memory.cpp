// surface_run_peak_bytes: the textured mesh's estimate plus synthesis buffers per vertex.

#include "texgen/synthesis/surface/memory.hpp"

#include <algorithm>

#include "texgen/surfaces/texturing/textured_mesh.hpp"

namespace texgen::synthesis {

namespace {

/// Per synthesis vertex (all levels): the remeshed level, its tangent frames, unfolded
/// neighbourhood discs, candidates and the closest-point structure the bake queries
/// (measured on the bunny: about 720 bytes a vertex over the bake's own estimate).
constexpr long double kBytesPerVertex = 2048.0L;
/// The coarser levels: each has about a quarter of the vertices of the next finer one.
constexpr long double kAllLevels = 4.0L / 3.0L;
/// Per exemplar texel: its stack and neighbourhood tables.
constexpr long double kBytesPerExemplarTexel = 1024.0L;

}  // namespace

long double surface_run_peak_bytes(const Exemplar& exemplar, const surfaces::SurfaceMesh& mesh,
                                   const SurfaceOptions& options, int map_size) {
  const long double finest =
      std::min(static_cast<long double>(finest_surface_vertices(exemplar, mesh.mesh, options)),
               static_cast<long double>(options.max_vertices));
  const long double texels = static_cast<long double>(exemplar.width()) * exemplar.height_px();
  return surfaces::textured_mesh_peak_bytes(map_size, mesh.mesh.n_faces(), false, 0) +
         kBytesPerVertex * kAllLevels * finest + kBytesPerExemplarTexel * texels;
}

}  // namespace texgen::synthesis
