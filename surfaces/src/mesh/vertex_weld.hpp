#pragma once
// Merging vertices at (nearly) the same position, used by repair and the glTF reader.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace texgen::surfaces::detail {

/// For every position, the index of the vertex it merges into: the lowest-index earlier
/// vertex within `tolerance` (object units) that is not itself merged, or itself.
/// `tolerance` 0 merges equal positions only (-0 equals +0; NaN never merges).
/// Deterministic: the result depends only on the positions and their order.
std::vector<std::uint32_t> weld_map(std::span<const glm::dvec3> positions, double tolerance);

}  // namespace texgen::surfaces::detail
