#pragma once
// A radix-2 complex FFT in place, in one and two dimensions (double precision): enough to
// measure the spectrum of a map, no faster than it needs to be.

#include <complex>
#include <cstddef>
#include <span>

namespace texgen::procedural::spectrum_impl {

/// Whether n is a power of two >= 2.
bool is_power_of_two(std::size_t n);

/// Forward (sign -1) or inverse (sign +1, unscaled) DFT of `data` in place; its size must be
/// a power of two.
void fft(std::span<std::complex<double>> data, int sign);

/// 2D DFT of the n x n row-major `data` in place (rows, then columns); n a power of two.
void fft_2d(std::span<std::complex<double>> data, std::size_t n, int sign);

}  // namespace texgen::procedural::spectrum_impl
