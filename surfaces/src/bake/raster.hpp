#pragma once
// Rasterises the faces of an atlas into a per-texel owner map: which face each texel's
// sample comes from and whether the texel lies inside it or in its evaluated border.

#include <cstdint>
#include <span>
#include <vector>

#include "bake/faces.hpp"

namespace texgen::surfaces::detail {

/// What a texel of the atlas is.
enum class TexelKind : std::uint8_t {
  gutter = 0,   ///< not evaluated: filled by push-pull
  border = 1,   ///< outside every chart, within the edge dilation: nearest chart point
  covered = 2,  ///< centre inside a chart triangle
};

/// Owner of every texel, row-major, size x size (row 0 at the top).
struct TexelOwners {
  int size = 0;
  std::vector<std::int32_t> face;  ///< face index, -1 for gutter texels
  std::vector<TexelKind> kind;
  std::size_t covered = 0;
  std::size_t border = 0;
};

/// Rasterises `faces` (texel-space corners) into a size x size map. A texel centre inside
/// several triangles belongs to the lowest face index. A texel covered by none but within
/// Chebyshev distance `edge_dilation` of some triangles belongs to the (Euclidean) nearest,
/// the lowest index on ties. Runs in parallel (TBB, the caller's arena) over 64x64 tiles;
/// the result does not depend on the thread count.
TexelOwners rasterise_atlas(std::span<const BakeFace> faces, int size, int edge_dilation);

}  // namespace texgen::surfaces::detail
