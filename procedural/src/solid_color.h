#pragma once
// Colour helpers of the solid patterns.

#include <cstddef>

#include <glm/vec3.hpp>

#include "texgen/procedural/color_ramp.hpp"

namespace texgen::procedural::solid_impl {

/// Mean linear colour of ramp(profile(u)) over u uniform in [0, 1) (midpoint rule, 4096
/// samples): what a periodic term of the pattern averages to once it is filtered away.
template <class Profile>
glm::vec3 mean_color(const ColorRamp& ramp, Profile profile) {
  constexpr std::size_t kSamples = 4096;
  glm::dvec3 sum{0.0};
  for (std::size_t i = 0; i < kSamples; ++i) {
    const double u = (static_cast<double>(i) + 0.5) / static_cast<double>(kSamples);
    sum += glm::dvec3(ramp.evaluate(static_cast<float>(profile(u))));
  }
  return glm::vec3(sum / static_cast<double>(kSamples));
}

/// a + (b - a) * w.
inline glm::vec3 mix_color(const glm::vec3& a, const glm::vec3& b, float w) {
  return a + (b - a) * w;
}

}  // namespace texgen::procedural::solid_impl
