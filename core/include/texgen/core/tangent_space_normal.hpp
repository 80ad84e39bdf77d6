#pragma once
/// \file
/// The tangent-space normal of a height field, shared by every domain that writes normal
/// maps (2D tile, mesh atlas) so they encode the same way.

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "texgen/core/field.hpp"

namespace texgen::core {

/// Unit tangent-space normal (x along sample.tangent, y along sample.bitangent, z along the
/// normal) of a height field whose object-space gradient at `sample` is `gradient`
/// (object units per object unit): normalize(-grad . T, -grad . B, 1).
inline glm::vec3 tangent_space_normal(const glm::vec3& gradient, const SurfaceSample& sample) {
  return glm::normalize(
      glm::vec3(-glm::dot(gradient, sample.tangent), -glm::dot(gradient, sample.bitangent), 1.0f));
}

}  // namespace texgen::core
