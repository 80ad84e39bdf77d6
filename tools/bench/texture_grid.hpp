#pragma once
/// \file
/// The points the throughput benchmark evaluates: texels of a flat texture, as a renderer
/// or baker would request them, stored as structure-of-arrays.

#include <cstddef>
#include <vector>

namespace texgen::bench {

/// `count` texel centres of a square-ish grid covering [0,1)^2 of the plane z = `z`, in row
/// order (row width ceil(sqrt(count))), as SoA coordinates in position units.
struct TextureGrid {
  std::vector<double> x, y, z;
  std::size_t size() const { return x.size(); }
};

/// Builds the grid; `count` >= 1, `z` in position units (default 0.37: not a lattice plane).
TextureGrid make_texture_grid(std::size_t count, double z = 0.37);

}  // namespace texgen::bench
