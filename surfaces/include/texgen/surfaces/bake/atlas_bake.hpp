#pragma once
/// \file
/// The mesh UV-atlas domain: rasterises every triangle of a mesh with uvs into a square map,
/// gives each covered texel its surface sample, evaluates a field there and produces a
/// texture set whose gutters are filled so filtering and MIP levels show no seams.

#include <cstddef>
#include <string>

#include <OpenImageIO/imagebuf.h>

#include "texgen/core/field.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/core/texture_set.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces {

/// How an atlas is baked.
struct AtlasBakeOptions {
  int size = 2048;  ///< map edge in texels, 1..16384; default 2048
  /// Texels outside the charts, within this many texels of one (Chebyshev distance from the
  /// texel centre), that are still *evaluated*, at the nearest point of the nearest chart
  /// triangle, so filtered taps across a chart edge read real field values. 0..64; default 4:
  /// enough for bilinear filtering down to MIP level 2, whose 4x4-texel averages at a chart
  /// edge reach 3-4 texels out (with 2, tightly packed atlases failed the MIP level 2 seam
  /// test). The rest of the gutter is filled by push-pull.
  int edge_dilation = 4;
  std::string name = "texture";  ///< texture set name (file prefix); default "texture"
};

/// A baked atlas.
struct AtlasBake {
  /// The maps (size x size, same layout and manifest conventions as core::bake_tile).
  core::TextureSet set;
  /// 1 channel float: 1 inside a chart, 0.5 evaluated border (edge dilation), 0 gutter
  /// (filled by push-pull).
  OIIO::ImageBuf coverage;
  std::size_t covered_texels = 0;  ///< texels whose centre lies inside a chart triangle
  std::size_t border_texels = 0;   ///< texels evaluated by edge dilation
};

/// Bakes `field` into the uv atlas of `mesh` with `threads` worker threads (0 = all cores).
///
/// Texel (i, j) is centred at uv ((i + 0.5) / size, 1 - (j + 0.5) / size) (uv origin
/// bottom-left, row 0 at the top of the image as in core::bake_tile). A texel whose centre
/// lies inside a triangle's uv image (edges included) gets the sample at that point:
/// position = barycentric interpolation of the corners (double), normal = normalised
/// interpolated vertex normal (the face normal where that vanishes), tangent frame from
/// face_tangents() + shading_frame() (tangent_frame.hpp), footprint = sqrt(3D area / uv
/// area) / size of the triangle (object units per texel). Overlapping charts are resolved
/// deterministically: the lowest face index wins. Parts of charts outside [0, 1]^2 are not
/// baked (no wrapping). Triangles with (almost) zero uv area or non-finite uvs cover no
/// texels; triangles with zero 3D area are point-sampled (footprint 0).
///
/// The normal map is the tangent-space normal of the field's height gradient projected on
/// the sample's tangent and bitangent (core::tangent_space_normal); fields without an
/// analytic gradient get central differences over half a footprint along the tangent and
/// bitangent (a flat normal where the footprint is 0). Gutter texels of every map are filled
/// by push-pull; filled normals are renormalised.
///
/// Deterministic: the same bytes whatever the thread count. `progress` advances by one unit
/// per evaluated map row: give it a total of `options.size`. The manifest holds generator,
/// parameters, size, domain "uv_atlas", mesh, edge_dilation, overlap rule, texel counts and
/// timings_ms (rasterise, evaluate, gutter_fill, bake).
///
/// Throws core::Error when the mesh has no uvs or no faces, no triangle reaches a texel,
/// size or edge_dilation is out of range, the name is invalid, threads < 0, the field's
/// height amplitude is not finite and >= 0, or the maps exceed the machine's memory.
AtlasBake bake_atlas(const core::Field& field, const SurfaceMesh& mesh,
                     const AtlasBakeOptions& options, int threads, core::Progress& progress);

}  // namespace texgen::surfaces
