#pragma once
// The output at one stack level: a periodic grid of exemplar coordinates (the mosaic) and,
// per position, the exemplar neighbourhood found nearest to the mosaic's neighbourhood there.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

namespace texgen::synthesis::plane {

struct LevelGrid {
  int width = 0, height = 0;
  std::vector<glm::ivec2> coord;  ///< exemplar texel shown at each output texel
  std::vector<int> nearest;       ///< centre index of the nearest exemplar neighbourhood
  std::vector<float> cost;        ///< its squared distance (no penalty)

  std::size_t size() const { return static_cast<std::size_t>(width) * height; }
  std::size_t at(int x, int y) const {
    return static_cast<std::size_t>(wrap(y, height)) * width + wrap(x, width);
  }
  /// v modulo n in [0, n); offsets are at most a neighbourhood, so one add or subtract
  /// almost always does (a division per neighbour was the search's largest cost).
  static int wrap(int v, int n) {
    if (v >= 0 && v < n) return v;
    if (v < 0 && v >= -n) return v + n;
    if (v >= n && v < 2 * n) return v - n;
    v %= n;
    return v < 0 ? v + n : v;
  }
};

/// Deterministic 64-bit hash of (seed, stream, index): splitmix64 rounds.
inline std::uint64_t mix(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + stream * 0xD1B54A32D192ED03ULL + index;
  for (int round = 0; round < 2; ++round) {
    z += 0x9E3779B97F4A7C15ULL;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
  }
  return z;
}

/// Uniform integer in [0, n) from a hash.
inline int pick(std::uint64_t hash, int n) {
  return static_cast<int>((hash >> 11) % static_cast<std::uint64_t>(n));
}

}  // namespace texgen::synthesis::plane
