// Iterative radix-2 Cooley-Tukey FFT with precomputed twiddles.

#include "spectrum_fft.h"

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

namespace texgen::procedural::spectrum_impl {

bool is_power_of_two(std::size_t n) {
  return n >= 2 && (n & (n - 1)) == 0;
}

void fft(std::span<std::complex<double>> data, int sign) {
  const std::size_t n = data.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {  // bit-reversal permutation
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(data[i], data[j]);
  }
  std::vector<std::complex<double>> twiddle(n / 2);
  for (std::size_t k = 0; k < n / 2; ++k) {
    const double angle = static_cast<double>(sign) * 2.0 * std::numbers::pi *
                         static_cast<double>(k) / static_cast<double>(n);
    twiddle[k] = {std::cos(angle), std::sin(angle)};
  }
  for (std::size_t length = 2; length <= n; length <<= 1) {
    const std::size_t half = length / 2;
    const std::size_t stride = n / length;
    for (std::size_t start = 0; start < n; start += length) {
      for (std::size_t k = 0; k < half; ++k) {
        const std::complex<double> t = twiddle[k * stride] * data[start + k + half];
        data[start + k + half] = data[start + k] - t;
        data[start + k] += t;
      }
    }
  }
}

void fft_2d(std::span<std::complex<double>> data, std::size_t n, int sign) {
  for (std::size_t row = 0; row < n; ++row) fft(data.subspan(row * n, n), sign);
  std::vector<std::complex<double>> column(n);
  for (std::size_t x = 0; x < n; ++x) {
    for (std::size_t y = 0; y < n; ++y) column[y] = data[y * n + x];
    fft(column, sign);
    for (std::size_t y = 0; y < n; ++y) data[y * n + x] = column[y];
  }
}

}  // namespace texgen::procedural::spectrum_impl
