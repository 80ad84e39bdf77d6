#pragma once
// Bilinear lookups into a one-channel float map by uv (origin bottom-left, texel centres at
// (i + 0.5) / width), clamped to the edge texels or repeating.

#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <glm/vec2.hpp>

namespace texgen::surfaces::detail {

class DisplacementSampler {
 public:
  /// Copies `map` (one float channel, finite values). Throws core::Error otherwise.
  DisplacementSampler(const OIIO::ImageBuf& map, bool repeat);

  /// The bilinearly interpolated value at `uv`.
  double sample(const glm::dvec2& uv) const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int wrap_x(long x) const;
  int wrap_y(long y) const;
  double texel(int x, int y) const {
    return static_cast<double>(values_[static_cast<std::size_t>(y) * width_ + x]);
  }

  std::vector<float> values_;
  int width_ = 0;
  int height_ = 0;
  bool repeat_ = false;
};

}  // namespace texgen::surfaces::detail
