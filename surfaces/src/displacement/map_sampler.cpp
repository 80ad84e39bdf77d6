#include "displacement/map_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "texgen/core/error.hpp"

namespace texgen::surfaces::detail {

DisplacementSampler::DisplacementSampler(const OIIO::ImageBuf& map, bool repeat) : repeat_(repeat) {
  const OIIO::ImageSpec& spec = map.spec();
  if (!map.initialized() || spec.width <= 0 || spec.height <= 0) {
    throw core::Error("displacement map", "is empty: give a one-channel float image");
  }
  if (spec.nchannels != 1) {
    throw core::Error("displacement map", "has " + std::to_string(spec.nchannels) +
                                              " channels: give one channel (object units "
                                              "along the normal)");
  }
  width_ = spec.width;
  height_ = spec.height;
  values_.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_));
  if (!map.get_pixels(map.roi(), OIIO::TypeDesc::FLOAT, values_.data())) {
    throw core::Error("displacement map", "cannot read its pixels: " + map.geterror());
  }
  for (const float v : values_) {
    if (!std::isfinite(v)) {
      throw core::Error("displacement map",
                        "holds a NaN or infinite value: every texel must "
                        "be a finite displacement in object units");
    }
  }
}

int DisplacementSampler::wrap_x(long x) const {
  if (repeat_) return static_cast<int>(((x % width_) + width_) % width_);
  return static_cast<int>(std::clamp<long>(x, 0, width_ - 1));
}

int DisplacementSampler::wrap_y(long y) const {
  if (repeat_) return static_cast<int>(((y % height_) + height_) % height_);
  return static_cast<int>(std::clamp<long>(y, 0, height_ - 1));
}

double DisplacementSampler::sample(const glm::dvec2& uv) const {
  // Continuous texel coordinates, row 0 at the top (v = 1).
  const double x = uv.x * width_ - 0.5;
  const double y = (1.0 - uv.y) * height_ - 0.5;
  const double fx0 = std::floor(x);
  const double fy0 = std::floor(y);
  const double tx = x - fx0;
  const double ty = y - fy0;
  // Keep huge uvs from overflowing the integer conversion.
  const long x0 = static_cast<long>(std::clamp(fx0, -1e9, 1e9));
  const long y0 = static_cast<long>(std::clamp(fy0, -1e9, 1e9));
  const int xa = wrap_x(x0), xb = wrap_x(x0 + 1);
  const int ya = wrap_y(y0), yb = wrap_y(y0 + 1);
  const double top = texel(xa, ya) * (1.0 - tx) + texel(xb, ya) * tx;
  const double bottom = texel(xa, yb) * (1.0 - tx) + texel(xb, yb) * tx;
  return top * (1.0 - ty) + bottom * ty;
}

}  // namespace texgen::surfaces::detail
