#include "transfer/map_sampler.hpp"

#include <algorithm>
#include <cmath>

#include "texgen/core/srgb.hpp"

namespace texgen::synthesis::detail {
namespace {

std::vector<float> pixels_of(const OIIO::ImageBuf& image) {
  std::vector<float> out(static_cast<std::size_t>(image.spec().width) * image.spec().height *
                         image.spec().nchannels);
  image.get_pixels(image.roi(), OIIO::TypeDesc::FLOAT, out.data());
  return out;
}

int wrap(int v, int n) {
  v %= n;
  return v < 0 ? v + n : v;
}

}  // namespace

std::size_t MapSampler::index(int x, int y) const {
  if (edges_ == MapEdges::wrap) {
    x = wrap(x, width_);
    y = wrap(y, height_);
  } else {
    x = std::clamp(x, 0, width_ - 1);
    y = std::clamp(y, 0, height_ - 1);
  }
  return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
         static_cast<std::size_t>(x);
}

MapSampler::MapSampler(const SynthesizedMaps& maps, MapPlacement placement, MapEdges edges)
    : width_(maps.color.spec().width), height_(maps.color.spec().height), edges_(edges) {
  color_ = pixels_of(maps.color);
  for (float& v : color_) v = static_cast<float>(core::srgb_to_linear(static_cast<double>(v)));
  const std::vector<float> h = pixels_of(maps.height);
  const float scale = static_cast<float>(2.0 * placement.relief * placement.texel_size);
  height_map_.resize(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) height_map_[i] = (h[i] - 0.5f) * scale;
  // Slopes (object units per object unit) along +x (right) and +y (up, OpenGL).
  slope_.resize(2 * h.size());
  if (maps.normal.initialized()) {
    const std::vector<float> n = pixels_of(maps.normal);
    for (std::size_t i = 0; i < h.size(); ++i) {
      const float nz = std::max(n[3 * i + 2], 0.05f);
      slope_[2 * i] = -n[3 * i] / nz;
      slope_[2 * i + 1] = -n[3 * i + 1] / nz;
    }
  } else {
    const float per_texel = static_cast<float>(1.0 / placement.texel_size);
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) {
        const auto at = [&](int xx, int yy) { return height_map_[index(xx, yy)]; };
        // One-sided at clamped edges: the difference spans one texel less there.
        const float across = edges_ == MapEdges::wrap || (x > 0 && x < width_ - 1) ? 0.5f : 1.0f;
        const float down = edges_ == MapEdges::wrap || (y > 0 && y < height_ - 1) ? 0.5f : 1.0f;
        const std::size_t i = static_cast<std::size_t>(y) * width_ + x;
        slope_[2 * i] = across * (at(x + 1, y) - at(x - 1, y)) * per_texel;
        slope_[2 * i + 1] = down * (at(x, y - 1) - at(x, y + 1)) * per_texel;  // rows go down
      }
  }
  amplitude_ = static_cast<float>(placement.relief * placement.texel_size);
}

MapValue MapSampler::at(double x, double y) const {
  const double x0 = std::floor(x), y0 = std::floor(y);
  const int ix = static_cast<int>(x0), iy = static_cast<int>(y0);
  const std::size_t i00 = index(ix, iy), i10 = index(ix + 1, iy), i01 = index(ix, iy + 1),
                    i11 = index(ix + 1, iy + 1);
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const auto mix = [&](const std::vector<float>& data, std::size_t channels, std::size_t c) {
    const float a = data[i00 * channels + c] * (1.0f - fx) + data[i10 * channels + c] * fx;
    const float d = data[i01 * channels + c] * (1.0f - fx) + data[i11 * channels + c] * fx;
    return a * (1.0f - fy) + d * fy;
  };
  MapValue v;
  v.color = {mix(color_, 3, 0), mix(color_, 3, 1), mix(color_, 3, 2)};
  v.height = mix(height_map_, 1, 0);
  v.slope = {mix(slope_, 2, 0), mix(slope_, 2, 1)};
  return v;
}

}  // namespace texgen::synthesis::detail
