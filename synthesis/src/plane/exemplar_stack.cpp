#include "exemplar_stack.hpp"

#include "exemplar/gaussian_blur.hpp"

#include <algorithm>
#include <cmath>

namespace texgen::synthesis::plane {

int StackLevel::index(glm::ivec2 texel) const {
  const int x = std::clamp(texel.x - margin, 0, valid_width - 1);
  const int y = std::clamp(texel.y - margin, 0, valid_height - 1);
  return y * valid_width + x;
}

int max_stack_levels(const Exemplar& exemplar, int radius) {
  const int shorter = std::min(exemplar.width(), exemplar.height_px());
  int levels = 1;
  // Level l's neighbourhood spans 2 * radius * 2^l texels.
  while (levels < 8 && 2 * radius * (1 << levels) <= shorter / 2) ++levels;
  return levels;
}

StackLevel build_stack_level(const Exemplar& exemplar, int level, int radius) {
  StackLevel out;
  out.spacing = 1 << level;
  out.width = exemplar.width();
  out.height = exemplar.height_px();
  out.radius = radius;
  out.margin = std::min(radius * out.spacing, (std::min(out.width, out.height) - 1) / 2);
  out.valid_width = out.width - 2 * out.margin;
  out.valid_height = out.height - 2 * out.margin;
  const int edge = 2 * radius + 1;
  out.row_stride = (edge * kFeatureChannels + 3) / 4 * 4;
  out.dim = edge * out.row_stride;
  out.centres.resize(out.centre_count());
  for (std::size_t i = 0; i < out.centres.size(); ++i)
    out.centres[i] = {out.margin + static_cast<int>(i) % out.valid_width,
                      out.margin + static_cast<int>(i) / out.valid_width};

  std::vector<float> pixels(static_cast<std::size_t>(out.width) * out.height * kFeatureChannels);
  exemplar.color.get_pixels(exemplar.color.roi(), OIIO::TypeDesc::FLOAT, pixels.data());
  out.color = detail::gaussian_blur(pixels, out.width, out.height, kFeatureChannels,
                                    level == 0 ? 0.0 : 0.5 * out.spacing);

  out.neighbourhoods.assign(out.centre_count() * static_cast<std::size_t>(out.dim), 0.0f);
  for (int i = 0; i < static_cast<int>(out.centre_count()); ++i) {
    const glm::ivec2 c = out.centre(i);
    float* vector = &out.neighbourhoods[static_cast<std::size_t>(i) * out.dim];
    for (int dy = -radius; dy <= radius; ++dy) {
      float* v = vector + (dy + radius) * out.row_stride;
      for (int dx = -radius; dx <= radius; ++dx) {
        const glm::ivec2 t{std::clamp(c.x + dx * out.spacing, 0, out.width - 1),
                           std::clamp(c.y + dy * out.spacing, 0, out.height - 1)};
        const float* rgb = out.texel_color(t);
        for (int k = 0; k < kFeatureChannels; ++k) *v++ = rgb[k];
      }
    }
  }
  std::vector<double> mean(static_cast<std::size_t>(out.dim), 0.0);
  const std::size_t n = out.centre_count();
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < out.dim; ++k)
      mean[static_cast<std::size_t>(k)] += static_cast<double>(out.neighbourhoods[i * out.dim + k]);
  for (double& m : mean) m /= static_cast<double>(n);
  double spread = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < out.dim; ++k) {
      const double d = static_cast<double>(out.neighbourhoods[i * out.dim + k]) -
                       mean[static_cast<std::size_t>(k)];
      spread += d * d;
    }
  out.spread = static_cast<float>(spread / static_cast<double>(n));
  return out;
}

}  // namespace texgen::synthesis::plane
