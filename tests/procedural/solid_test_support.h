#pragma once
// Helpers shared by the solid texture tests: evaluating a field at points.

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "texgen/core/field.hpp"

namespace texgen::procedural::testing {

/// The field at one point.
inline core::FieldSample sample_at(const core::Field& field, const glm::dvec3& position,
                                   float footprint = 0.0f) {
  core::SurfaceSample in;
  in.position = position;
  in.footprint = footprint;
  core::FieldSample out;
  field.evaluate({&in, 1}, {&out, 1});
  return out;
}

/// The field at many points, in one batch.
inline std::vector<core::FieldSample> samples_at(const core::Field& field,
                                                 const std::vector<glm::dvec3>& positions,
                                                 float footprint = 0.0f) {
  std::vector<core::SurfaceSample> in(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    in[i].position = positions[i];
    in[i].footprint = footprint;
  }
  std::vector<core::FieldSample> out(positions.size());
  field.evaluate(in, out);
  return out;
}

/// `count` reproducible pseudo-random points in [lo, hi)^3.
inline std::vector<glm::dvec3> random_positions(std::size_t count, double lo, double hi,
                                                std::uint64_t seed = 1) {
  std::uint64_t state = seed * 0x9E3779B97F4A7C15ull + 1;
  const auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;  // [0, 1)
  };
  std::vector<glm::dvec3> points(count);
  for (glm::dvec3& p : points) {
    const double x = next(), y = next(), z = next();
    p = glm::dvec3(lo) + (hi - lo) * glm::dvec3(x, y, z);
  }
  return points;
}

/// Bitwise equality of two samples (colour, height, gradient).
inline bool same_bits(const core::FieldSample& a, const core::FieldSample& b) {
  return a.color == b.color && a.height == b.height && a.height_gradient == b.height_gradient;
}

}  // namespace texgen::procedural::testing
