#pragma once
// The squared distance between two neighbourhood vectors of a stack level, stopping early:
// the inner loop of every search (in the plane and on surfaces).

#include "quality/float4.hpp"

namespace texgen::synthesis::plane {

/// Squared distance, stopping once it reaches `bound` (checked per neighbourhood row; rows
/// are padded to whole Float4s with zeros in both vectors).
inline float neighbourhood_distance(const float* a, const float* b, int rows, int row_stride,
                                    float bound) {
  float sum = 0.0f;
  for (int r = 0; r < rows; ++r, a += row_stride, b += row_stride) {
    detail::Float4 acc{0.0f, 0.0f, 0.0f, 0.0f};
    for (int j = 0; j < row_stride; j += 4) {
      const detail::Float4 d = detail::load4(a + j) - detail::load4(b + j);
      acc += d * d;
    }
    sum += detail::horizontal_sum(acc);
    if (sum >= bound) return sum;
  }
  return sum;
}

}  // namespace texgen::synthesis::plane
