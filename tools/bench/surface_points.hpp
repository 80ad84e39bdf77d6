#pragma once
/// \file
/// Noise sample positions where surface bakes put them: the texel positions of a mesh's uv
/// atlas, in atlas order (chart by chart, row by row), as `texgen mesh` bakes them.

#include <cstddef>
#include <string>

#include "texture_grid.hpp"

namespace texgen::bench {

/// Points on a surface and where they came from.
struct SurfacePoints {
  TextureGrid points;  ///< x, y, z of each point, texture units (the mesh's unit frame)
  std::string source;  ///< the mesh file, or "built-in torus"
  int atlas_size = 0;  ///< edge of the atlas whose texels they are
};

/// The first `count` (>= 1) texel positions of the uv atlas that `texgen mesh` builds for
/// `mesh_path` (repaired, in its unit object frame: largest extent 1 texture unit), baked
/// at the smallest size of 256, 384, 512, 768, 1024, ... with at least `count`
/// evaluated texels (chart interiors and their 2-texel borders). An empty `mesh_path` takes
/// the built-in torus of `texgen mesh`. Throws core::Error when the mesh cannot be read.
SurfacePoints atlas_texel_points(const std::string& mesh_path, std::size_t count);

}  // namespace texgen::bench
