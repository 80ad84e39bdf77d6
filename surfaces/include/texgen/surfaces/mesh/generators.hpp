#pragma once
/// \file
/// Meshes made in code, for tests and as built-in default meshes. All are centred on the
/// origin, counter-clockwise (outward normals), and returned as RawMesh so that meshes an
/// OpenMesh TriMesh cannot hold (the non-manifold fan) can be made too. Sizes are in object
/// units.

#include <cstddef>

#include "texgen/surfaces/mesh/raw_mesh.hpp"

namespace texgen::surfaces {

/// Latitude/longitude sphere: `rings` >= 2 bands pole to pole, `segments` >= 3 around.
/// V = 2 + (rings - 1) * segments, F = 2 * segments * (rings - 1), genus 0.
/// UVs: u = longitude / 2pi, v = latitude from the south pole, with a seam at u = 0.
RawMesh make_uv_sphere(std::size_t rings = 16, std::size_t segments = 32, double radius = 1.0);

/// Torus around z: `rings` >= 3 around the big circle, `sides` >= 3 around the tube.
/// V = rings * sides, F = 2 * rings * sides, genus 1. UVs with seams in both directions.
RawMesh make_torus(std::size_t rings = 32, std::size_t sides = 16, double major_radius = 1.0,
                   double minor_radius = 0.25);

/// Axis-aligned cube as 6 quads (12 triangles once built), 8 vertices, genus 0; every quad
/// maps the full unit uv square (seams on all edges).
RawMesh make_cube(double size = 2.0);

/// The unit square [0,1]^2 in z = 0 as `quads` x `quads` quads (>= 1), normal +z, uvs = (x, y):
/// one boundary loop, genus 0.
RawMesh make_unit_square(std::size_t quads = 4);

/// make_uv_sphere() without the faces around the north pole: one boundary loop, genus 0.
/// `removed_rings` in [1, rings - 1] bands are taken off (with the vertices only they used).
RawMesh make_sphere_with_hole(std::size_t rings = 16, std::size_t segments = 32,
                              std::size_t removed_rings = 2, double radius = 1.0);

/// `fins` >= 3 triangles sharing the edge (0,0,0)-(0,0,1): a non-manifold edge.
/// V = fins + 2, F = fins.
RawMesh make_nonmanifold_fan(std::size_t fins = 3);

/// A strip of `quads` >= 2 unit quads (2 triangles each) along x, then defects appended:
/// one zero-area triangle on collinear vertices, one triangle repeating a vertex, and a
/// duplicate of the first triangle. F = 2 * quads + 3 with 3 degenerate/duplicate faces.
RawMesh make_degenerate_strip(std::size_t quads = 4);

/// `mesh` with every corner on its own vertex (an unwelded triangle soup like an STL file):
/// positions repeat, uvs stay per corner.
RawMesh make_soup(const RawMesh& mesh);

}  // namespace texgen::surfaces
