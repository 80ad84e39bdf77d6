// The memory estimate of a textured-mesh job (texgen mesh --max-memory).

#include <algorithm>

#include "texgen/core/memory_budget.hpp"
#include "texgen/surfaces/texturing/textured_mesh.hpp"

namespace texgen::surfaces {

long double textured_mesh_peak_bytes(int map_size, std::size_t triangles, bool displace,
                                     std::size_t max_triangles) {
  // Per texel: the texture set (core's estimate) and the bake's chart rasters and samples.
  constexpr long double kBakeBytesPerTexel = 48.0L;
  // Per triangle: OpenMesh's connectivity and properties, the atlas, the displacement's
  // refinement queue and the exported file's text, all alive at once near the end.
  constexpr long double kBytesPerTriangle = 600.0L;
  const long double texels = static_cast<long double>(map_size) * map_size;
  const long double faces =
      static_cast<long double>(displace ? std::max(triangles, max_triangles) : triangles);
  return core::texture_set_peak_bytes(map_size, map_size) + kBakeBytesPerTexel * texels +
         kBytesPerTriangle * faces;
}

}  // namespace texgen::surfaces
