#pragma once
// Decorrelated seeds for the several noises of one pattern, from the user's seed.

#include <cstdint>

namespace texgen::procedural::solid_impl {

/// Seed of noise `stream` (0 = the pattern's main noise, which uses `seed` itself) of a
/// pattern seeded with `seed`: a SplitMix64 finaliser, so neighbouring seeds and streams
/// give unrelated noises.
inline std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  if (stream == 0) return seed;
  std::uint64_t z = seed + stream * 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace texgen::procedural::solid_impl
