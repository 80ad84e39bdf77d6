#pragma once
// Internal: separable Gaussian blur of an interleaved image with clamped edges, shared by the
// synthesis stack and the exemplar checks.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace texgen::synthesis::detail {

/// `image` (width x height x channels, interleaved) blurred by a Gaussian of `sigma` texels
/// (reach 3 sigma, at least one texel); sigma <= 0 returns the image as is.
template <class T>
std::vector<T> gaussian_blur(const std::vector<T>& image, int width, int height, int channels,
                             double sigma) {
  if (sigma <= 0.0) return image;
  const int reach = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  std::vector<double> kernel(static_cast<std::size_t>(2 * reach + 1));
  double sum = 0.0;
  for (int i = -reach; i <= reach; ++i) {
    kernel[static_cast<std::size_t>(i + reach)] = std::exp(-0.5 * i * i / (sigma * sigma));
    sum += kernel[static_cast<std::size_t>(i + reach)];
  }
  for (double& k : kernel) k /= sum;
  const auto index = [&](int x, int y, int c) {
    return (static_cast<std::size_t>(std::clamp(y, 0, height - 1)) * width +
            static_cast<std::size_t>(std::clamp(x, 0, width - 1))) *
               channels +
           c;
  };
  std::vector<T> rows(image.size()), out(image.size());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c) {
        double acc = 0.0;
        for (int i = -reach; i <= reach; ++i)
          acc += kernel[static_cast<std::size_t>(i + reach)] *
                 static_cast<double>(image[index(x + i, y, c)]);
        rows[index(x, y, c)] = static_cast<T>(acc);
      }
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c) {
        double acc = 0.0;
        for (int i = -reach; i <= reach; ++i)
          acc += kernel[static_cast<std::size_t>(i + reach)] *
                 static_cast<double>(rows[index(x, y + i, c)]);
        out[index(x, y, c)] = static_cast<T>(acc);
      }
  return out;
}

}  // namespace texgen::synthesis::detail
