// Band-limiting (footprint > 0) against point sampling and supersampling, on a small image of
// fBm whose finest octaves lie far beyond the image's Nyquist limit.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>
#include <glm/vec4.hpp>

#include "texgen/procedural/noise.hpp"

namespace tp = texgen::procedural;

namespace {

/// 64x64 pixels over [0,1)^2 of the plane z = 0.37; one pixel is 1/64 units wide, so the
/// Nyquist limit is 32 cycles/unit (0.5 cycles per pixel).
constexpr int kSize = 64;
constexpr double kPixel = 1.0 / kSize;
constexpr double kPlaneZ = 0.37;
constexpr auto kPixelFootprint = static_cast<float>(kPixel);

/// 10 octaves from 0.08 cycles per pixel (incommensurate with the pixel grid, so no octave's
/// lattice lines up with pixel centres) to 40 cycles per pixel: the top 7 lie beyond Nyquist.
constexpr int kOctaves = 10;
const double kFirstFrequency = kSize / (4.0 * std::numbers::pi);

tp::NoiseSpec fbm(int octaves, double frequency = kFirstFrequency) {
  tp::NoiseSpec spec;
  spec.basis.kind = tp::Basis::gradient;
  spec.basis.dimensions = 3;
  spec.basis.seed = 7;
  spec.fractal.kind = tp::Fractal::fbm;
  spec.fractal.frequency = frequency;
  spec.fractal.octaves = octaves;
  spec.fractal.lacunarity = 2.0;
  spec.fractal.gain = 0.5;
  return spec;
}

std::uint64_t mix(std::uint64_t v) {
  v += 0x9E3779B97F4A7C15ull;
  v = (v ^ (v >> 30)) * 0xBF58476D1CE4E5B9ull;
  v = (v ^ (v >> 27)) * 0x94D049BB133111EBull;
  return v ^ (v >> 31);
}

double unit(std::uint64_t hash) {
  return static_cast<double>(hash >> 11) * 0x1.0p-53;
}

/// Image of `spec` with n x n samples per pixel (n = 1: the pixel centre; else stratified
/// and jittered), each sample with filter width `footprint`; a pixel is its samples' mean.
std::vector<double> render(const tp::NoiseSpec& spec, int n, float footprint) {
  const auto spp = static_cast<std::size_t>(n * n);
  const std::size_t count = static_cast<std::size_t>(kSize * kSize) * spp;
  std::vector<double> xs(count), ys(count), zs(count, kPlaneZ);
  std::vector<float> footprints(count, footprint), values(count);
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t pixel = k / spp, s = k % spp;
    double jx = 0.5, jy = 0.5;
    if (n > 1) {
      const std::uint64_t h = mix(k);
      jx = unit(h);
      jy = unit(mix(h));
    }
    const auto sub = static_cast<std::size_t>(n);
    xs[k] = (static_cast<double>(pixel % kSize) + (static_cast<double>(s % sub) + jx) / n) * kPixel;
    ys[k] = (static_cast<double>(pixel / kSize) + (static_cast<double>(s / sub) + jy) / n) * kPixel;
  }
  tp::PointBatch points;
  points.count = count;
  points.x = xs.data();
  points.y = ys.data();
  points.z = zs.data();
  points.footprint = footprints.data();
  tp::SampleBatch out;
  out.value = values.data();
  tp::evaluate(spec, points, out);

  std::vector<double> image(static_cast<std::size_t>(kSize * kSize), 0.0);
  for (std::size_t k = 0; k < count; ++k) image[k / spp] += static_cast<double>(values[k]);
  for (double& v : image) v /= static_cast<double>(spp);
  return image;
}

double rms_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / static_cast<double>(a.size()));
}

double rms(const std::vector<double>& a) {
  return rms_difference(a, std::vector<double>(a.size(), 0.0));
}

/// Largest residual of the least-squares fit b ~ alpha a + beta.
double max_affine_residual(const std::vector<double>& a, const std::vector<double>& b) {
  const auto n = static_cast<double>(a.size());
  double ma = 0.0, mb = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ma += a[i] / n;
    mb += b[i] / n;
  }
  double cov = 0.0, var = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    cov += (a[i] - ma) * (b[i] - mb);
    var += (a[i] - ma) * (a[i] - ma);
  }
  const double alpha = cov / var;
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, std::abs(b[i] - (mb + alpha * (a[i] - ma))));
  }
  return worst;
}

/// True when an octave of frequency `frequency` gets weight 0 at footprint `footprint`: a
/// one-octave noise seen through that footprint is then the same constant everywhere.
bool octave_is_faded_out(double frequency, float footprint) {
  const tp::NoiseSpec one = fbm(1, frequency);
  const float first = tp::evaluate(one, glm::dvec4(0.1, 0.2, kPlaneZ, 0.0), footprint).value;
  for (int i = 1; i < 64; ++i) {
    const glm::dvec4 p(0.1 + 0.37 * i, 0.2 + 0.61 * i, kPlaneZ, 0.0);
    if (tp::evaluate(one, p, footprint).value != first) return false;
  }
  return true;
}

}  // namespace

TEST(BandLimit, OneBandLimitedSampleIsCloserToTheFilteredImageThanOnePointSample) {
  const tp::NoiseSpec spec = fbm(kOctaves);
  const std::vector<double> reference = render(spec, 4, 0.0f);  // 16 spp box filter
  const double point_error = rms_difference(render(spec, 1, 0.0f), reference);
  const double band_limited_error = rms_difference(render(spec, 1, kPixelFootprint), reference);
  // The aliased octaves carry a visible share of the signal, so the comparison means something.
  ASSERT_GT(point_error, 0.03 * rms(reference));
  EXPECT_LT(band_limited_error, point_error)
      << "band-limited " << band_limited_error << ", point " << point_error;
}

TEST(BandLimit, OctavesFromTheFirstFadedOutOneOnHaveNoEffect) {
  // The first octave whose weight reaches 0 at a one-pixel footprint must come before the
  // last octave of the spec, or band limiting would save no work here.
  int first_faded = 0;
  while (first_faded < kOctaves &&
         !octave_is_faded_out(kFirstFrequency * std::pow(2.0, first_faded), kPixelFootprint)) {
    ++first_faded;
  }
  ASSERT_LT(first_faded, kOctaves) << "no octave of " << kOctaves << " is faded out";
  ASSERT_GT(first_faded, 1);

  // Dropping those octaves from the spec changes nothing but the normalisation (by the sum
  // of all octaves' amplitudes): the images are the same up to an affine rescaling.
  const std::vector<double> all = render(fbm(kOctaves), 1, kPixelFootprint);
  const std::vector<double> truncated = render(fbm(first_faded), 1, kPixelFootprint);
  const double signal = rms(truncated);
  ASSERT_GT(signal, 0.05);
  EXPECT_LT(max_affine_residual(truncated, all), 1e-5 * signal);

  // The check can tell: dropping one more octave (which still has weight) is visible.
  const std::vector<double> one_fewer = render(fbm(first_faded - 1), 1, kPixelFootprint);
  EXPECT_GT(max_affine_residual(one_fewer, all), 1e-3 * signal);
}
