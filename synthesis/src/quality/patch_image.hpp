#pragma once
/// \file
/// Internal: an image laid out for patch comparisons (RGB plus a zero fourth lane per pixel)
/// and the exact patch distance the nearest-neighbour search is defined by.

#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>

#include "quality/float4.hpp"

namespace texgen::synthesis::detail {

/// The pixels of one image and the grid of its k x k patches (top-left corners, row-major).
struct PatchImage {
  int width = 0;               ///< pixels
  int height = 0;              ///< pixels
  int k = 0;                   ///< patch side
  int columns = 0;             ///< patch positions per row: width - k + 1
  int rows = 0;                ///< patch rows: height - k + 1
  std::vector<Float4> pixels;  ///< (R, G, B, 0) row-major
  float max_abs = 0;           ///< largest |value| over the RGB values

  int count() const { return columns * rows; }
  /// Top-left pixel of patch `index`.
  const Float4* patch(int index) const {
    return pixels.data() + static_cast<size_t>(index / columns) * static_cast<size_t>(width) +
           static_cast<size_t>(index % columns);
  }
};

/// Reads `image` (see measure_quality for the channel rule). Throws core::Error naming
/// `role` when it is empty, smaller than k x k or holds a non-finite value.
PatchImage make_patch_image(const OIIO::ImageBuf& image, int k, const std::string& role);

/// Whether candidate patch `c` (row stride `c_stride` pixels) beats the best so far: its
/// squared distance to query patch `q` (stride `q_stride`), summed over the k*k*3 values, is
/// below `best`, or equal to it when `tie_wins` (the candidate has the lower index). Stops
/// at the first patch row whose partial sum already loses. On success `distance` is the sum.
/// The same (q, c) pair always gives the same bits, on every SIMD target.
inline bool patch_beats(const Float4* q, int q_stride, const Float4* c, int c_stride, int k,
                        float best, bool tie_wins, float& distance) {
  Float4 acc = {0.0f, 0.0f, 0.0f, 0.0f};
  for (int r = 0; r < k; ++r) {
    const Float4* qr = q + static_cast<size_t>(r) * static_cast<size_t>(q_stride);
    const Float4* cr = c + static_cast<size_t>(r) * static_cast<size_t>(c_stride);
    for (int p = 0; p < k; ++p) {
      const Float4 d = qr[p] - cr[p];
      acc += d * d;
    }
    // Lane sums only grow and horizontal_sum is monotone: a partial sum that loses means
    // the full one loses too.
    const float s = horizontal_sum(acc);
    if (s > best || (s == best && !tie_wins)) return false;
  }
  distance = horizontal_sum(acc);
  return true;
}

}  // namespace texgen::synthesis::detail
