#pragma once
// The surface sample of one atlas texel: where on its owner face it lies and the frame there.

#include "bake/faces.hpp"
#include "bake/raster.hpp"
#include "texgen/core/field.hpp"

namespace texgen::surfaces::detail {

/// Sample of texel (i, j) of a `size` map owned by `face` as `kind` (covered: at the texel
/// centre; border: at the face point nearest to it). Position is the barycentric
/// interpolation of the corners, the normal the normalised interpolated vertex normal (the
/// face normal where that vanishes), tangent and bitangent from shading_frame().
core::SurfaceSample texel_sample(const BakeFace& face, TexelKind kind, int i, int j, int size);

}  // namespace texgen::surfaces::detail
