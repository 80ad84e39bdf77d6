#pragma once
// Stratified sample positions from a hash of (pixel, sample, stream): every sample is a pure
// function of its indices, so images do not depend on thread count or tile order.

#include <cmath>
#include <cstdint>

#include <glm/vec2.hpp>

namespace texgen::surfaces::render_detail {

inline std::uint64_t mix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// Two numbers in [0, 1) from the indices.
inline glm::dvec2 hash_unit2(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  const std::uint64_t h = mix64(mix64(mix64(a) ^ b) ^ c);
  constexpr double kScale = 1.0 / 4294967296.0;
  return {static_cast<double>(h >> 32) * kScale, static_cast<double>(h & 0xFFFFFFFFull) * kScale};
}

/// Position of sample `index` of `count` inside a unit square: cell (index % columns,
/// index / columns) of a rows x columns grid with rows * columns == count exactly (rows the
/// largest divisor of count <= sqrt(count)), jittered by `jitter` in [0,1)^2. Every cell gets
/// one sample, so the pixel average is unbiased for any count (a prime count gives strips).
/// One sample sits at the centre.
inline glm::dvec2 stratified(int index, int count, glm::dvec2 jitter) {
  if (count <= 1) return {0.5, 0.5};
  int rows = static_cast<int>(std::floor(std::sqrt(static_cast<double>(count))));
  while (count % rows != 0) --rows;
  const int columns = count / rows;
  return {(index % columns + jitter.x) / columns, (index / columns + jitter.y) / rows};
}

}  // namespace texgen::surfaces::render_detail
