#pragma once
// Evaluates a field at every owned texel of an atlas and writes colour, height and
// tangent-space normal.

#include <span>

#include "bake/faces.hpp"
#include "bake/raster.hpp"
#include "texgen/core/field.hpp"
#include "texgen/core/progress.hpp"

namespace texgen::surfaces::detail {

/// Interleaved float maps of owners.size^2 texels: colour (3), height (1), normal (3).
struct AtlasMaps {
  float* color;
  float* height;
  float* normal;
};

/// Evaluates `field` at the sample of every covered or border texel, row by row in parallel
/// (TBB, the caller's arena), in chunks of at most 256 samples per row, so the bytes do not
/// depend on the thread count. Gutter texels are left untouched. Advances `progress` by one
/// unit per row.
void evaluate_atlas(const core::Field& field, std::span<const BakeFace> faces,
                    const TexelOwners& owners, const AtlasMaps& maps, core::Progress& progress);

}  // namespace texgen::surfaces::detail
