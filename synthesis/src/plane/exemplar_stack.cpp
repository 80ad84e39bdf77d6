#include "exemplar_stack.hpp"

#include "exemplar/gaussian_blur.hpp"

#include <algorithm>
#include <cmath>

namespace texgen::synthesis::plane {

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
  out.row_reach = (edge * kFeatureChannels + 7) / 8 * 8;
  out.centres.resize(out.centre_count());
  for (std::size_t i = 0; i < out.centres.size(); ++i)
    out.centres[i] = {out.margin + static_cast<int>(i) % out.valid_width,
                      out.margin + static_cast<int>(i) / out.valid_width};

  std::vector<float> pixels(static_cast<std::size_t>(out.width) * out.height * kFeatureChannels);
  exemplar.color.get_pixels(exemplar.color.roi(), OIIO::TypeDesc::FLOAT, pixels.data());
  out.color = detail::gaussian_blur(pixels, out.width, out.height, kFeatureChannels,
                                    level == 0 ? 0.0 : 0.5 * out.spacing);

  out.color4.assign(static_cast<std::size_t>(out.width) * out.height * 4, 0.0f);
  for (std::size_t t = 0; t < static_cast<std::size_t>(out.width) * out.height; ++t)
    for (int k = 0; k < kFeatureChannels; ++k)
      out.color4[t * 4 + static_cast<std::size_t>(k)] = out.color[t * kFeatureChannels + k];

  // Phase (px, py) holds texel (x' * spacing + px, y' * spacing + py) at sample (x' + radius,
  // y' + radius), clamped into the exemplar.
  const int s = out.spacing;
  const int phase_width = (out.width + s - 1) / s + 2 * radius;
  const int phase_height = (out.height + s - 1) / s + 2 * radius;
  out.sample_pitch = phase_width * kFeatureChannels;
  const std::size_t phase_size = static_cast<std::size_t>(out.sample_pitch) * phase_height;
  out.samples.assign(
      phase_size * static_cast<std::size_t>(s * s) + static_cast<std::size_t>(out.row_reach), 0.0f);
  for (int py = 0; py < s; ++py)
    for (int px = 0; px < s; ++px) {
      float* phase = &out.samples[phase_size * static_cast<std::size_t>(py * s + px)];
      for (int by = 0; by < phase_height; ++by)
        for (int bx = 0; bx < phase_width; ++bx) {
          const glm::ivec2 t{std::clamp((bx - radius) * s + px, 0, out.width - 1),
                             std::clamp((by - radius) * s + py, 0, out.height - 1)};
          const float* rgb = out.texel_color(t);
          for (int k = 0; k < kFeatureChannels; ++k)
            phase[static_cast<std::size_t>(by) * out.sample_pitch + bx * kFeatureChannels + k] =
                rgb[k];
        }
    }
  out.rows_at.resize(out.centre_count());
  for (std::size_t i = 0; i < out.centres.size(); ++i) {
    const glm::ivec2 c = out.centres[i];
    // Centre sample (c / s + radius) less radius samples: the first row's first sample.
    out.rows_at[i] = static_cast<int>(phase_size) * ((c.y % s) * s + c.x % s) +
                     (c.y / s) * out.sample_pitch + (c.x / s) * kFeatureChannels;
  }

  // The spread, over the vectors' edge * edge * 3 floats (the padding adds nothing).
  const int row_floats = edge * kFeatureChannels;
  const std::size_t n = out.centre_count();
  std::vector<double> mean(static_cast<std::size_t>(edge * row_floats), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const float* v = out.rows(static_cast<int>(i));
    for (int r = 0; r < edge; ++r)
      for (int k = 0; k < row_floats; ++k)
        mean[static_cast<std::size_t>(r * row_floats + k)] +=
            static_cast<double>(v[r * out.sample_pitch + k]);
  }
  for (double& m : mean) m /= static_cast<double>(n);
  double spread = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const float* v = out.rows(static_cast<int>(i));
    for (int r = 0; r < edge; ++r)
      for (int k = 0; k < row_floats; ++k) {
        const double d = static_cast<double>(v[r * out.sample_pitch + k]) -
                         mean[static_cast<std::size_t>(r * row_floats + k)];
        spread += d * d;
      }
  }
  out.spread = static_cast<float>(spread / static_cast<double>(n));
  return out;
}

}  // namespace texgen::synthesis::plane
