#pragma once
/// \file
/// Internal: four (or eight) floats in one SIMD register (GCC/Clang vector extension; SSE2 on
/// x86-64, NEON on ARM, scalar code elsewhere; eight are two registers where AVX is off).
/// Element-wise IEEE operations, so results are the same bits on every target.

#include <cstdint>
#include <cstring>

namespace texgen::synthesis::detail {

typedef float Float4 __attribute__((vector_size(16)));
typedef int Int4 __attribute__((vector_size(16)));  ///< lane masks of Float4 comparisons

typedef float Float8 __attribute__((vector_size(32)));
typedef int Int8 __attribute__((vector_size(32)));  ///< lane masks of Float8 comparisons

/// Eight floats from p (by reference: a Float8 passed by value would change the ABI between
/// functions built with and without AVX).
inline void load8(Float8& v, const float* p) {
  std::memcpy(&v, p, sizeof v);
}

inline Float4 load4(const float* p) {
  Float4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

/// (v0 + v1) + (v2 + v3): monotone in every lane, so a partial sum of non-negative terms
/// never exceeds the full one.
inline float horizontal_sum(Float4 v) {
  return (v[0] + v[1]) + (v[2] + v[3]);
}

inline Float4 max4(Float4 a, Float4 b) {
  return a > b ? a : b;
}

/// Whether any lane of a comparison mask is set.
inline bool any_lane(Int4 mask) {
  std::uint64_t low, high;
  std::memcpy(&low, &mask, sizeof low);
  std::memcpy(&high, reinterpret_cast<const char*>(&mask) + sizeof low, sizeof high);
  return (low | high) != 0;
}

}  // namespace texgen::synthesis::detail
