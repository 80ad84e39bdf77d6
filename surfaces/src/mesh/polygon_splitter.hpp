#pragma once
// Chooses how a mesh's polygons are split into triangles so that the split does not damage
// the surface: a diagonal that is also a side of another polygon, or a diagonal already used
// by one, would put three or four triangles on one edge (two quads sharing two sides are
// common in modelled meshes). Each polygon tries ear clipping from every starting corner
// and takes the first whose diagonals are all new.

#include <array>
#include <cstdint>
#include <span>
#include <unordered_set>
#include <vector>

#include <glm/vec3.hpp>

#include "texgen/surfaces/mesh/raw_mesh.hpp"

namespace texgen::surfaces::detail {

class PolygonSplitter {
 public:
  /// Remembers the sides of every polygon of `raw` (only when it has polygons > 3 corners).
  explicit PolygonSplitter(const RawMesh& raw);

  /// Triangles (indices into the polygon's corners, same orientation) of the polygon with
  /// distinct vertex ids `vertices` at `points`.
  std::vector<std::array<std::uint32_t, 3>> split(std::span<const std::uint32_t> vertices,
                                                  std::span<const glm::dvec3> points);

 private:
  std::unordered_set<std::uint64_t> taken_edges_;
};

}  // namespace texgen::surfaces::detail
