#pragma once
/// \file
/// Triplanar (box) projection of a tileable texture set: the maps are projected along x, y
/// and z and blended by the surface normal, so a mesh needs no uvs. Each projection reads
/// unmirrored from the side it faces; its bump or normal map is turned into a surface
/// gradient in the surface's own frame before the blend (Mikkelsen 2020), so a flat map
/// leaves the normal exactly as it was.

#include <glm/vec3.hpp>

namespace texgen::surfaces {

/// Where the tile lies on the object and how sharply the projections hand over.
struct TriplanarMapping {
  /// Object point at the centre of a tile (object units): projection coordinates are
  /// (p - origin) * tiles_per_unit + 0.5 along the projection plane's u axis, and that over
  /// `aspect` along its v axis.
  glm::dvec3 origin{0.0};
  /// Tiles per object unit along u, finite and > 0; default 1.
  double tiles_per_unit = 1.0;
  /// The tile's height over its width, finite and > 0: 1 for a square set, h / w for a
  /// `--region` crop of w x h texels; default 1.
  double aspect = 1.0;
  /// Blend exponent k, 1..64: projection a weighs |n_a|^k / sum_b |n_b|^k with n the
  /// interpolated (unperturbed) normal. Larger k narrows the blend zones; default 4.
  double sharpness = 4.0;
};

/// Projection axes, for a normal n and axis a (0 = x, 1 = y, 2 = z), s = sign(n_a) (+1 at 0):
///   x: +u = (0, 0, -s), +v = +y;   y: +u = +x, +v = (0, 0, -s);   z: +u = (s, 0, 0), +v = +y.
/// (+u x +v = s e_a: each projection is seen unmirrored from outside.) The built-in plane
/// seen from +z therefore gets exactly its own uvs when the tile spans it.

}  // namespace texgen::surfaces
