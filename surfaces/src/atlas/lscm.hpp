#pragma once
// Flattening one chart: least-squares conformal maps (Levy et al. 2002) for charts of several
// faces, the triangle's own shape for a chart of one.

#include "atlas/faces.hpp"
#include "atlas/layout.hpp"

namespace texgen::surfaces::detail {

/// Solves LSCM for the layout's faces (none degenerate, edge-connected) with two pinned
/// vertices, roughly the farthest apart pair, pinned at their 3D distance along +u; the map
/// is then positively oriented. Uvs are in object units up to one scale factor. Returns false
/// when the sparse solve fails or gives non-finite uvs.
bool flatten_lscm(const AtlasFaces& table, ChartLayout& layout);

/// Lays out a one-face chart: its 3D shape in its plane (isometric, positive orientation),
/// or for a degenerate face an equilateral triangle with 1/1000 of the face's longest edge
/// as side (of the mesh's mean edge length, or of 1, when that is zero).
void flatten_single_face(const AtlasFaces& table, ChartLayout& layout);

}  // namespace texgen::surfaces::detail
