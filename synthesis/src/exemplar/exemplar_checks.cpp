#include "texgen/synthesis/exemplar/exemplar_checks.hpp"

#include "exemplar/gaussian_blur.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <OpenImageIO/imagebufalgo.h>

namespace texgen::synthesis {
namespace {

std::vector<double> luminance(const Exemplar& exemplar) {
  const int w = exemplar.width(), h = exemplar.height_px();
  std::vector<float> rgb(static_cast<std::size_t>(w) * h * 3);
  exemplar.color.get_pixels(exemplar.color.roi(), OIIO::TypeDesc::FLOAT, rgb.data());
  std::vector<double> y(static_cast<std::size_t>(w) * h);
  for (std::size_t i = 0; i < y.size(); ++i)
    y[i] = 0.299 * static_cast<double>(rgb[3 * i]) + 0.587 * static_cast<double>(rgb[3 * i + 1]) +
           0.114 * static_cast<double>(rgb[3 * i + 2]);
  return y;
}

double variance(const std::vector<double>& v) {
  double mean = 0.0, sq = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  for (double x : v) sq += (x - mean) * (x - mean);
  return sq / static_cast<double>(v.size());
}

std::string fixed(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  return text;
}

}  // namespace

ExemplarStatistics exemplar_statistics(const Exemplar& exemplar, int neighbourhood) {
  const int w = exemplar.width(), h = exemplar.height_px();
  const std::vector<double> y = luminance(exemplar);
  ExemplarStatistics stats;
  stats.neighbourhoods_across = static_cast<double>(std::min(w, h)) / neighbourhood;
  const double total = variance(y);
  if (total <= 1e-12) return stats;  // a flat exemplar is stationary and has no structure
  std::vector<double> means;
  for (int by = 0; by < 3; ++by)
    for (int bx = 0; bx < 3; ++bx) {
      double sum = 0.0;
      int count = 0;
      for (int yy = by * h / 3; yy < (by + 1) * h / 3; ++yy)
        for (int xx = bx * w / 3; xx < (bx + 1) * w / 3; ++xx, ++count)
          sum += y[static_cast<std::size_t>(yy) * w + xx];
      if (count > 0) means.push_back(sum / count);
    }
  stats.block_mean_spread = std::sqrt(variance(means) / total);
  stats.large_scale_share =
      variance(detail::gaussian_blur(y, w, h, 1, std::min(w, h) / 6.0)) / total;
  return stats;
}

std::vector<std::string> exemplar_warnings(const Exemplar& exemplar, int neighbourhood) {
  const ExemplarStatistics stats = exemplar_statistics(exemplar, neighbourhood);
  std::vector<std::string> warnings;
  if (stats.neighbourhoods_across < kFewNeighbourhoods) {
    warnings.push_back("the exemplar is only " + fixed(stats.neighbourhoods_across) +
                       " neighbourhoods across (fewer than 2): expect near-verbatim copies; "
                       "give a larger exemplar or a smaller neighbourhood");
  }
  if (stats.block_mean_spread > kNonStationarySpread) {
    warnings.push_back("the exemplar is not stationary (its 3x3 block means spread " +
                       fixed(stats.block_mean_spread) +
                       " standard deviations, a gradient or a single object): synthesis "
                       "repeats a texture, it cannot keep a layout");
  }
  if (stats.large_scale_share > kLargeStructureShare) {
    warnings.push_back("structures about as large as the exemplar hold " +
                       fixed(100.0 * stats.large_scale_share) +
                       "% of its variance: the result cannot show them whole; give a larger "
                       "sample");
  }
  return warnings;
}

}  // namespace texgen::synthesis
