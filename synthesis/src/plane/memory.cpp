// plane_run_peak_bytes: the texture set's estimate plus synthesis buffers per output pixel.

#include "texgen/synthesis/plane/memory.hpp"

#include "texgen/core/memory_budget.hpp"

namespace texgen::synthesis {

namespace {

/// Per output pixel beyond the texture set: the coordinate maps (finest and coarser levels),
/// the synthesised colour/height/normal maps, search costs and votes. Measured: 88 bytes a
/// pixel in all between 256² and 1024² (pebbles), of which the set's own estimate takes 38.
constexpr long double kBytesPerPixel = 96.0L;
/// Per exemplar texel: its Gaussian stack, neighbourhood tables and channels.
constexpr long double kBytesPerExemplarTexel = 1024.0L;

}  // namespace

long double plane_run_peak_bytes(int size, long double exemplar_texels) {
  const long double pixels = static_cast<long double>(size) * size;
  return core::texture_set_peak_bytes(size, size) + kBytesPerPixel * pixels +
         kBytesPerExemplarTexel * exemplar_texels;
}

}  // namespace texgen::synthesis
