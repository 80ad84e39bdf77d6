#pragma once
// Push-pull gutter filling (Gortler et al. 1996, "The Lumigraph", 3.3): texels nobody
// evaluated take smooth values from the evaluated ones around them, so bilinear filtering
// and MIP levels near chart edges do not pull in black.

#include <cstdint>
#include <span>

namespace texgen::surfaces::detail {

/// One image to fill: width x height texels of `channels` interleaved floats, row-major.
struct FillPlane {
  float* pixels;
  int channels;
};

/// Fills every texel of every plane whose `known` flag (width x height, row-major) is 0,
/// leaving known texels untouched. All planes share the mask, so they are filled together.
/// Pull: a pyramid of half-size levels, each texel the mean of its known children (known
/// when any child is). Push: from the coarsest level down, every unknown texel takes the
/// bilinear interpolation (clamped at the edges) of the level above.
/// Parallel over rows (TBB, the caller's arena); the result does not depend on it.
/// Returns false, changing nothing, when no texel is known.
bool push_pull_fill(std::span<const FillPlane> planes, int width, int height,
                    std::span<const std::uint8_t> known);

/// Renormalises the 3-channel vectors of the texels whose `known` flag is 0; a vector that
/// averaged out to (almost) zero becomes (0, 0, 1).
void renormalize_filled(std::span<float> normals, std::span<const std::uint8_t> known);

}  // namespace texgen::surfaces::detail
