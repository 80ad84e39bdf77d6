// Periodogram (of the periodic component) and the lattice-artefact figures of its rings.

#include "texgen/procedural/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>
#include <stdexcept>
#include <string>

#include "spectrum_fft.h"

namespace texgen::procedural {
namespace {

using Complex = std::complex<double>;

double median_of(std::vector<double>& values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

/// Signed frequency of wrapped bin index i.
double signed_frequency(std::size_t i, std::size_t n) {
  return i <= n / 2 ? static_cast<double>(i) : static_cast<double>(i) - static_cast<double>(n);
}

/// |DFT|^2 / n^2 of the map.
std::vector<double> raw_periodogram(std::span<const float> map, std::size_t n) {
  std::vector<Complex> u(map.begin(), map.end());
  spectrum_impl::fft_2d(u, n, -1);
  std::vector<double> power(n * n);
  const double scale = 1.0 / static_cast<double>(n * n);
  for (std::size_t i = 0; i < power.size(); ++i) power[i] = std::norm(u[i]) * scale;
  return power;
}

/// C-infinity step from 0 (t <= 0) to 1 (t >= 1).
double smooth_step(double t) {
  if (t <= 0.0) return 0.0;
  if (t >= 1.0) return 1.0;
  return 1.0 / (1.0 + std::exp(1.0 / t - 1.0 / (1.0 - t)));
}

/// The radial window of pixel (x, y): 1 within a quarter of the edge from the centre, down
/// to 0 at half the edge with a C-infinity taper.
double window(std::size_t x, std::size_t y, std::size_t n) {
  const double centre = 0.5 * static_cast<double>(n);
  const double inner = 0.25 * static_cast<double>(n), outer = 0.5 * static_cast<double>(n);
  const double r =
      std::hypot(static_cast<double>(x) + 0.5 - centre, static_cast<double>(y) + 0.5 - centre);
  return 1.0 - smooth_step((r - inner) / (outer - inner));
}

/// The map minus its mean, times the window, over the window's RMS (so white noise keeps its
/// power per bin).
std::vector<float> tapered(std::span<const float> map, std::size_t n) {
  double mean = 0.0;
  for (float v : map) mean += static_cast<double>(v);
  mean /= static_cast<double>(map.size());
  std::vector<double> w(n * n);
  double sum_square = 0.0;
  for (std::size_t y = 0; y < n; ++y) {
    for (std::size_t x = 0; x < n; ++x) {
      w[y * n + x] = window(x, y, n);
      sum_square += w[y * n + x] * w[y * n + x];
    }
  }
  const double scale = 1.0 / std::sqrt(sum_square / static_cast<double>(n * n));
  std::vector<float> out(n * n);
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = static_cast<float>(scale * w[i] * (static_cast<double>(map[i]) - mean));
  }
  return out;
}

}  // namespace

std::vector<double> periodogram(std::span<const float> map, std::size_t n, Edges edges) {
  if (!spectrum_impl::is_power_of_two(n) || map.size() != n * n) {
    throw std::invalid_argument("spectrum: the map must be n x n with n a power of two >= 2 (n = " +
                                std::to_string(n) + ", " + std::to_string(map.size()) + " values)");
  }
  return edges == Edges::taper ? raw_periodogram(tapered(map, n), n) : raw_periodogram(map, n);
}

SpectrumFigures measure_spectrum(std::span<const float> map, std::size_t n,
                                 const SpectrumOptions& options) {
  const std::vector<double> power = periodogram(map, n, options.edges);
  const double max_radius = options.max_radius_fraction * static_cast<double>(n);
  const auto first_ring = static_cast<int>(std::ceil(options.min_radius));
  const auto last_ring = static_cast<int>(std::floor(max_radius));
  if (last_ring < first_ring) return {};
  // Bins of each ring, split into axis and off-axis.
  const auto ring_count = static_cast<std::size_t>(last_ring + 1);
  std::vector<std::vector<double>> axis(ring_count), off_axis(ring_count);
  for (std::size_t y = 0; y < n; ++y) {
    const double ky = signed_frequency(y, n);
    for (std::size_t x = 0; x < n; ++x) {
      const double kx = signed_frequency(x, n);
      const auto ring = static_cast<long>(std::lround(std::hypot(kx, ky)));
      if (ring < first_ring || ring > last_ring) continue;
      auto& bins = (x == 0 || y == 0) ? axis : off_axis;
      bins[static_cast<std::size_t>(ring)].push_back(power[y * n + x]);
    }
  }
  const double floor =
      options.floor_factor * options.quantisation_step * options.quantisation_step / 12.0;
  SpectrumFigures figures;
  double axis_sum = 0.0, off_axis_sum = 0.0;
  std::size_t axis_bins = 0, off_axis_bins = 0;
  for (int ring = first_ring; ring <= last_ring; ++ring) {
    const auto r = static_cast<std::size_t>(ring);
    std::vector<double> all = axis[r];
    all.insert(all.end(), off_axis[r].begin(), off_axis[r].end());
    if (all.empty()) continue;
    const double largest = *std::max_element(all.begin(), all.end());
    const double median = median_of(all);
    if (!(median > floor)) continue;
    ++figures.rings;
    if (largest / median > figures.peak_ratio) {
      figures.peak_ratio = largest / median;
      figures.peak_radius = ring;
    }
    for (double p : axis[r]) axis_sum += p / median;
    for (double p : off_axis[r]) off_axis_sum += p / median;
    axis_bins += axis[r].size();
    off_axis_bins += off_axis[r].size();
  }
  if (axis_bins > 0 && off_axis_bins > 0 && off_axis_sum > 0.0) {
    figures.axis_ratio = (axis_sum / static_cast<double>(axis_bins)) /
                         (off_axis_sum / static_cast<double>(off_axis_bins));
  }
  return figures;
}

std::vector<float> power_law_field(std::size_t n, double exponent, std::uint64_t seed) {
  if (!spectrum_impl::is_power_of_two(n)) {
    throw std::invalid_argument("power_law_field: n = " + std::to_string(n) +
                                " is not a power of two >= 2");
  }
  std::mt19937_64 random(seed);
  std::normal_distribution<double> normal;
  std::vector<Complex> field(n * n);
  for (std::size_t y = 0; y < n; ++y) {
    for (std::size_t x = 0; x < n; ++x) {
      const double k = std::hypot(signed_frequency(x, n), signed_frequency(y, n));
      const double amplitude = k > 0.0 ? std::pow(k, -0.5 * exponent) : 0.0;
      const double re = normal(random), im = normal(random);
      field[y * n + x] = amplitude * Complex(re, im);
    }
  }
  spectrum_impl::fft_2d(field, n, +1);  // real part of a complex white-noise-shaped field
  double sum_square = 0.0;
  for (const Complex& c : field) sum_square += c.real() * c.real();
  const double scale = 1.0 / std::sqrt(sum_square / static_cast<double>(n * n));
  std::vector<float> out(n * n);
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = static_cast<float>(field[i].real() * scale);
  }
  return out;
}

float luminance(const glm::vec3& linear_rgb) {
  return 0.2126f * linear_rgb.r + 0.7152f * linear_rgb.g + 0.0722f * linear_rgb.b;
}

}  // namespace texgen::procedural
