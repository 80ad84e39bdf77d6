// The memory estimate of a preview render.

#include "texgen/surfaces/preview/memory.hpp"

#include "texgen/core/memory_budget.hpp"

namespace texgen::surfaces {

long double preview_peak_bytes(int width, int height, int frames, int aovs, long double set_texels,
                               std::size_t triangles) {
  // Per pixel and frame: the float colour frame and the renderer's per-tile buffers, and while
  // one is written its float copy and its 8-bit encoding; per AOV pixel a float RGB image.
  // Measured: 27.3 bytes a pixel between 1024^2 and 4096^2 (docs/reliability.md).
  constexpr long double kBytesPerPixel = 16.0L;
  constexpr long double kWriteBytesPerPixel = 12.0L + 3.0L;
  constexpr long double kAovBytesPerPixel = 12.0L;
  // Per texel of the set: its float maps as read (7 channels) and their mip pyramids (4/3).
  constexpr long double kBytesPerSetTexel = 7 * 4 + 7 * 4 * 4.0L / 3.0L;
  // Per triangle: the mesh and Embree's BVH.
  constexpr long double kBytesPerTriangle = 400.0L;
  const long double pixels = static_cast<long double>(width) * height;
  return core::kProgramBaseBytes + pixels * (kBytesPerPixel + aovs * kAovBytesPerPixel) * frames +
         pixels * kWriteBytesPerPixel + kBytesPerSetTexel * set_texels +
         kBytesPerTriangle * static_cast<long double>(triangles);
}

}  // namespace texgen::surfaces
