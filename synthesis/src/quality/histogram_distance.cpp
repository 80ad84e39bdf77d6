#include <array>
#include <cmath>

#include "quality/image_figures.hpp"

namespace texgen::synthesis::detail {
namespace {

using Histogram = std::array<long long, 256>;

Histogram histogram(const PatchImage& image, int channel) {
  Histogram counts{};
  for (const Float4& p : image.pixels) {
    const long bin = std::lround(p[channel] * 255.0f);
    ++counts[static_cast<size_t>(bin < 0 ? 0 : bin > 255 ? 255 : bin)];
  }
  return counts;
}

}  // namespace

double histogram_w1(const PatchImage& a, const PatchImage& b) {
  const double na = static_cast<double>(a.pixels.size()), nb = static_cast<double>(b.pixels.size());
  double total = 0;
  for (int c = 0; c < 3; ++c) {
    const Histogram ha = histogram(a, c), hb = histogram(b, c);
    long long ca = 0, cb = 0;
    double sum = 0;
    for (size_t v = 0; v < 256; ++v) {  // W1 = integral of |CDF_a - CDF_b|
      ca += ha[v];
      cb += hb[v];
      sum += std::fabs(static_cast<double>(ca) / na - static_cast<double>(cb) / nb);
    }
    total += sum / 255.0;
  }
  return total / 3;
}

}  // namespace texgen::synthesis::detail
