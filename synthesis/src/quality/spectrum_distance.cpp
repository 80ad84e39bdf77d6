#include <cmath>
#include <complex>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <unsupported/Eigen/FFT>

#include "quality/image_figures.hpp"

namespace texgen::synthesis::detail {
namespace {

using Complex = std::complex<double>;

/// In-place 2D DFT (rows, then columns) of a width x height row-major array.
void fft_2d(std::vector<Complex>& data, int width, int height) {
  const size_t w = static_cast<size_t>(width), h = static_cast<size_t>(height);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, h), [&](const tbb::blocked_range<size_t>& r) {
    Eigen::FFT<double> fft;
    std::vector<Complex> in(w), out(w);
    for (size_t y = r.begin(); y != r.end(); ++y) {
      for (size_t x = 0; x < w; ++x) in[x] = data[y * w + x];
      fft.fwd(out, in);
      for (size_t x = 0; x < w; ++x) data[y * w + x] = out[x];
    }
  });
  tbb::parallel_for(tbb::blocked_range<size_t>(0, w), [&](const tbb::blocked_range<size_t>& r) {
    Eigen::FFT<double> fft;
    std::vector<Complex> in(h), out(h);
    for (size_t x = r.begin(); x != r.end(); ++x) {
      for (size_t y = 0; y < h; ++y) in[y] = data[y * w + x];
      fft.fwd(out, in);
      for (size_t y = 0; y < h; ++y) data[y * w + x] = out[y];
    }
  });
}

}  // namespace

std::vector<double> radial_log_spectrum(const PatchImage& image) {
  constexpr int kBins = 32;
  const int width = image.width, height = image.height;
  const size_t n = image.pixels.size();
  std::vector<Complex> lum(n);
  double mean = 0;
  for (size_t i = 0; i < n; ++i) {
    const Float4& p = image.pixels[i];
    const double v = 0.299 * static_cast<double>(p[0]) + 0.587 * static_cast<double>(p[1]) +
                     0.114 * static_cast<double>(p[2]);
    lum[i] = v;
    mean += v;
  }
  mean /= static_cast<double>(n);
  for (Complex& v : lum) v -= mean;
  fft_2d(lum, width, height);

  std::vector<double> sum(kBins, 0.0), count(kBins, 0.0);
  const double area = static_cast<double>(width) * static_cast<double>(height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double fy = (y <= height / 2 ? y : y - height) / static_cast<double>(height);
      const double fx = (x <= width / 2 ? x : x - width) / static_cast<double>(width);
      const double r = std::sqrt(fx * fx + fy * fy);
      const int bin = static_cast<int>(r / 0.5 * kBins);
      if (bin >= kBins) continue;
      sum[static_cast<size_t>(bin)] +=
          std::norm(
              lum[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)]) /
          area;
      count[static_cast<size_t>(bin)] += 1;
    }
  }
  std::vector<double> out;
  for (size_t b = 1; b < kBins; ++b) {
    out.push_back(std::log10((count[b] != 0 ? sum[b] / count[b] : 0) + 1e-12));
  }
  return out;
}

double spectrum_distance(const PatchImage& a, const PatchImage& b) {
  const std::vector<double> sa = radial_log_spectrum(a), sb = radial_log_spectrum(b);
  double sum = 0;
  for (size_t i = 0; i < sa.size(); ++i) sum += (sa[i] - sb[i]) * (sa[i] - sb[i]);
  return std::sqrt(sum / static_cast<double>(sa.size()));
}

}  // namespace texgen::synthesis::detail
