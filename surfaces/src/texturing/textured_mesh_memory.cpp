// The memory estimate of a textured-mesh job (texgen mesh --max-memory).

#include <algorithm>

#include "texgen/core/memory_budget.hpp"
#include "texgen/surfaces/texturing/textured_mesh.hpp"

namespace texgen::surfaces {

long double textured_mesh_peak_bytes(int map_size, std::size_t triangles, bool displace,
                                     std::size_t max_triangles) {
  // Per texel: the texture set (core's estimate) and the bake's chart rasters and samples.
  constexpr long double kBakeBytesPerTexel = 48.0L;
  // Per input triangle: the file as read, the parsed mesh and its OpenMesh surface, the atlas.
  // Per output triangle: the refined surface, the refinement queue and the exported text,
  // alive at once near the end. Calibrated on a 2,000,000-triangle grid at 2048² (measured
  // 1.96 GiB as it is, 2.67 GiB displaced to the 4,000,000 cap: 412 and 380 bytes a
  // triangle by those two runs), with a tenth more (docs/reliability.md).
  constexpr long double kBytesPerInputTriangle = 450.0L;
  constexpr long double kBytesPerOutputTriangle = 420.0L;
  const long double texels = static_cast<long double>(map_size) * map_size;
  const auto input = static_cast<long double>(triangles);
  const long double output =
      static_cast<long double>(displace ? std::max(triangles, max_triangles) : triangles);
  return core::texture_set_peak_bytes(map_size, map_size) + kBakeBytesPerTexel * texels +
         kBytesPerInputTriangle * input + kBytesPerOutputTriangle * output;
}

}  // namespace texgen::surfaces
