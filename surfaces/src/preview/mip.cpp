#include "preview/mip.hpp"

#include <algorithm>
#include <cmath>

#include "texgen/core/error.hpp"

namespace texgen::surfaces::render_detail {

namespace {

int wrap(int i, int n) {
  const int r = i % n;
  return r < 0 ? r + n : r;
}

}  // namespace

MipPyramid::MipPyramid(const OIIO::ImageBuf& image, int channels) : channels_(channels) {
  if (!image.initialized() || image.nchannels() < channels || channels < 1 || channels > 4) {
    throw core::Error("preview texture",
                      "needs an image with at least " + std::to_string(channels) + " channels");
  }
  const OIIO::ROI roi = image.roi();
  Level base{roi.width(), roi.height(), {}};
  base.texels.resize(static_cast<std::size_t>(base.width) * static_cast<std::size_t>(base.height) *
                     static_cast<std::size_t>(channels));
  OIIO::ROI first_channels = roi;
  first_channels.chbegin = 0;
  first_channels.chend = channels;
  image.get_pixels(first_channels, OIIO::TypeDesc::FLOAT, base.texels.data());
  levels_.push_back(std::move(base));
  while (levels_.back().width > 1 || levels_.back().height > 1) {
    const Level& fine = levels_.back();
    Level coarse{std::max(1, fine.width / 2), std::max(1, fine.height / 2), {}};
    coarse.texels.resize(static_cast<std::size_t>(coarse.width) *
                         static_cast<std::size_t>(coarse.height) *
                         static_cast<std::size_t>(channels));
    for (int y = 0; y < coarse.height; ++y) {
      for (int x = 0; x < coarse.width; ++x) {
        const int x0 = std::min(2 * x, fine.width - 1), x1 = std::min(2 * x + 1, fine.width - 1);
        const int y0 = std::min(2 * y, fine.height - 1), y1 = std::min(2 * y + 1, fine.height - 1);
        float* out =
            &coarse.texels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(coarse.width) +
                            static_cast<std::size_t>(x)) *
                           static_cast<std::size_t>(channels)];
        for (int c = 0; c < channels; ++c) {
          out[c] = 0.25f * (texel(fine, x0, y0)[c] + texel(fine, x1, y0)[c] +
                            texel(fine, x0, y1)[c] + texel(fine, x1, y1)[c]);
        }
      }
    }
    levels_.push_back(std::move(coarse));
  }
}

const float* MipPyramid::texel(const Level& level, int x, int y) const {
  return &level.texels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(level.width) +
                        static_cast<std::size_t>(x)) *
                       static_cast<std::size_t>(channels_)];
}

void MipPyramid::bilinear(int level_index, glm::dvec2 uv, float* out, Rows rows) const {
  const Level& level = levels_[static_cast<std::size_t>(std::clamp(level_index, 0, levels() - 1))];
  // Texel centres at (i + 0.5) / width; v runs up, rows run down.
  const double x = uv.x * level.width - 0.5;
  const double y = (1.0 - uv.y) * level.height - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const float tx = static_cast<float>(x - fx), ty = static_cast<float>(y - fy);
  const int x0 = wrap(static_cast<int>(fx), level.width), x1 = wrap(x0 + 1, level.width);
  int y0 = wrap(static_cast<int>(fy), level.height), y1 = wrap(y0 + 1, level.height);
  if (rows == Rows::clamp) {
    y0 = std::clamp(static_cast<int>(fy), 0, level.height - 1);
    y1 = std::clamp(static_cast<int>(fy) + 1, 0, level.height - 1);
  }
  const float* a = texel(level, x0, y0);
  const float* b = texel(level, x1, y0);
  const float* c = texel(level, x0, y1);
  const float* d = texel(level, x1, y1);
  for (int k = 0; k < channels_; ++k) {
    const float top = a[k] + (b[k] - a[k]) * tx;
    const float bottom = c[k] + (d[k] - c[k]) * tx;
    out[k] = top + (bottom - top) * ty;
  }
}

void MipPyramid::sample(glm::dvec2 uv, double lod, float* out) const {
  const double clamped = std::clamp(lod, 0.0, static_cast<double>(levels() - 1));
  const int fine = static_cast<int>(std::floor(clamped));
  const float blend = static_cast<float>(clamped - fine);
  bilinear(fine, uv, out);
  if (blend <= 0.0f || fine + 1 >= levels()) return;
  float coarse[4];
  bilinear(fine + 1, uv, coarse);
  for (int k = 0; k < channels_; ++k) out[k] += (coarse[k] - out[k]) * blend;
}

glm::dvec3 MipPyramid::level_gradient(int level, glm::dvec2 uv) const {
  const double du = 1.0 / width(level), dv = 1.0 / height(level);
  float centre = 0, left = 0, right = 0, down = 0, up = 0;
  float scratch[4];
  bilinear(level, uv, scratch);
  centre = scratch[0];
  bilinear(level, {uv.x - du, uv.y}, scratch);
  left = scratch[0];
  bilinear(level, {uv.x + du, uv.y}, scratch);
  right = scratch[0];
  bilinear(level, {uv.x, uv.y - dv}, scratch);
  down = scratch[0];
  bilinear(level, {uv.x, uv.y + dv}, scratch);
  up = scratch[0];
  return {centre, (static_cast<double>(right) - static_cast<double>(left)) / (2.0 * du),
          (static_cast<double>(up) - static_cast<double>(down)) / (2.0 * dv)};
}

glm::dvec3 MipPyramid::value_and_gradient(glm::dvec2 uv, double lod) const {
  const double clamped = std::clamp(lod, 0.0, static_cast<double>(levels() - 1));
  const int fine = static_cast<int>(std::floor(clamped));
  const double blend = clamped - fine;
  const glm::dvec3 g = level_gradient(fine, uv);
  if (blend <= 0.0 || fine + 1 >= levels()) return g;
  return g + (level_gradient(fine + 1, uv) - g) * blend;
}

double lod_from_derivatives(glm::dvec2 duv_dx, glm::dvec2 duv_dy, int width, int height) {
  const glm::dvec2 scale(width, height);
  const glm::dvec2 x = duv_dx * scale, y = duv_dy * scale;
  const double longest = std::sqrt(std::max(x.x * x.x + x.y * x.y, y.x * y.x + y.y * y.y));
  return longest > 0.0 && std::isfinite(longest) ? std::log2(longest) : 0.0;
}

}  // namespace texgen::surfaces::render_detail
