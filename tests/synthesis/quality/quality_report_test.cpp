#include "texgen/synthesis/quality/quality_report.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <nlohmann/json.hpp>

#include "quality/quality_test_images.hpp"
#include "texgen/core/error.hpp"

namespace texgen::synthesis {
namespace {

using testing::blank;
using testing::constant;
using testing::crop;
using testing::mosaic;
using testing::tiling;
using testing::white_noise;

void expect_same_figures(const QualityReport& a, const QualityReport& b) {
  EXPECT_EQ(a.coherence, b.coherence);
  EXPECT_EQ(a.completeness, b.completeness);
  EXPECT_EQ(a.copy_fraction, b.copy_fraction);
  EXPECT_EQ(a.max_copy, b.max_copy);
  EXPECT_EQ(a.mean_copy_region, b.mean_copy_region);
  EXPECT_EQ(a.usage_entropy, b.usage_entropy);
  EXPECT_EQ(a.unused, b.unused);
  EXPECT_EQ(a.hist_w1, b.hist_w1);
  EXPECT_EQ(a.spectrum_distance, b.spectrum_distance);
  EXPECT_EQ(a.patch, b.patch);
}

TEST(QualityReport, ExemplarAgainstItselfHasZeroCoherenceAndCompleteness) {
  const OIIO::ImageBuf exemplar = white_noise(40, 36, 1);
  const QualityReport r = measure_quality(exemplar, exemplar);
  EXPECT_EQ(r.coherence, 0.0);
  EXPECT_EQ(r.completeness, 0.0);
  // Every patch is its own nearest neighbour: one copy region, offset 0, all positions.
  EXPECT_EQ(r.copy_fraction, 1.0);
  EXPECT_EQ(r.max_copy, 1.0);
  EXPECT_EQ(r.mean_copy_region, 34.0 * 30.0);
  EXPECT_EQ(r.unused, 0.0);
  EXPECT_NEAR(r.usage_entropy, 1.0, 1e-12);
  EXPECT_EQ(r.hist_w1, 0.0);
  EXPECT_EQ(r.spectrum_distance, 0.0);
  EXPECT_EQ(r.patch, 7);
}

TEST(QualityReport, PeriodicTilingIsVerbatimCopyWithCoherenceZeroOnlyInsideTiles) {
  const OIIO::ImageBuf exemplar = white_noise(48, 48, 2);
  const OIIO::ImageBuf output = tiling(exemplar, 128, 128);
  const QualityReport r = measure_quality(exemplar, output);
  // Positions whose 7x7 patch lies inside one tile: (110 / 122)^2 = 0.813 of them, in
  // regions of 42x42, 42x26 and 26x26 >= 256 positions.
  EXPECT_GT(r.copy_fraction, 0.8);
  EXPECT_EQ(r.completeness, 0.0);  // every exemplar patch appears in the output
  // Patches across a tile seam are not in the (non-periodic) exemplar.
  EXPECT_GT(r.coherence, 0.0);
  // Inside one tile, away from its seams, every patch is an exemplar patch.
  const QualityReport inside = measure_quality(exemplar, crop(output, 52, 50, 40, 42));
  EXPECT_EQ(inside.coherence, 0.0);
  EXPECT_EQ(inside.copy_fraction, 1.0);
}

TEST(QualityReport, WhiteNoiseAgainstOtherWhiteNoiseHasNoVerbatimCopy) {
  const QualityReport r = measure_quality(white_noise(40, 40, 3), white_noise(64, 64, 4));
  EXPECT_EQ(r.copy_fraction, 0.0);
  EXPECT_LT(r.max_copy, 0.01);
  EXPECT_GT(r.coherence, 0.05);  // two independent uniforms differ by 1/6 in mean square
  EXPECT_LT(r.hist_w1, 0.02);
}

TEST(QualityReport, HistogramW1OfConstantAgainstShiftedConstantIsTheShift) {
  for (const int d : {1, 5, 40}) {
    const QualityReport r = measure_quality(constant(16, 12, 100), constant(20, 16, 100 + d));
    EXPECT_NEAR(r.hist_w1, d / 255.0, 1e-12) << "shift " << d;
    const double step = static_cast<double>(static_cast<float>(100 + d) / 255.0f) -
                        static_cast<double>(100.0f / 255.0f);
    EXPECT_NEAR(r.coherence, step * step, 1e-6 * step * step) << "shift " << d;
    EXPECT_NEAR(r.completeness, step * step, 1e-6 * step * step) << "shift " << d;
  }
}

TEST(QualityReport, SpectrumDistanceIsZeroForIdenticalImagesOnly) {
  const OIIO::ImageBuf image = white_noise(48, 40, 5);
  OIIO::ImageBuf copy = blank(48, 40);
  ASSERT_TRUE(copy.copy_pixels(image));
  EXPECT_EQ(measure_quality(image, copy).spectrum_distance, 0.0);
  // A blurred version has less power at high frequencies.
  const OIIO::ImageBuf blurred =
      OIIO::ImageBufAlgo::convolve(image, OIIO::ImageBufAlgo::make_kernel("gaussian", 5, 5));
  EXPECT_GT(measure_quality(image, blurred).spectrum_distance, 0.3);
}

TEST(QualityReport, GreyImageGivesTheFiguresOfItsRgbReplica) {
  const OIIO::ImageBuf grey_exemplar = white_noise(30, 28, 6, 1);
  const OIIO::ImageBuf rgb_exemplar = OIIO::ImageBufAlgo::channels(grey_exemplar, 3, {0, 0, 0});
  const OIIO::ImageBuf grey_output =
      OIIO::ImageBufAlgo::channels(mosaic(rgb_exemplar, 44, 40, 10, 7, 3), 1, {0});
  const OIIO::ImageBuf rgb_output = OIIO::ImageBufAlgo::channels(grey_output, 3, {0, 0, 0});
  ASSERT_EQ(grey_exemplar.spec().nchannels, 1);
  ASSERT_EQ(grey_output.spec().nchannels, 1);
  QualityOptions options;
  options.patch = 5;
  expect_same_figures(measure_quality(grey_exemplar, grey_output, options),
                      measure_quality(rgb_exemplar, rgb_output, options));
}

TEST(QualityReport, BadInputsAreRefused) {
  const OIIO::ImageBuf image = white_noise(16, 16, 8);
  for (const int k : {-1, 0, 1, 2, 4, 6}) {
    QualityOptions options;
    options.patch = k;
    EXPECT_THROW(measure_quality(image, image, options), core::Error) << "patch " << k;
  }
  // Narrower or lower than the patch.
  EXPECT_THROW(measure_quality(white_noise(6, 20, 9), image), core::Error);
  EXPECT_THROW(measure_quality(image, white_noise(20, 6, 9)), core::Error);
  QualityOptions nine;
  nine.patch = 9;
  EXPECT_THROW(measure_quality(white_noise(8, 8, 9), image, nine), core::Error);
  EXPECT_NO_THROW(measure_quality(white_noise(7, 7, 9), image));  // one patch is enough
  EXPECT_THROW(measure_quality(OIIO::ImageBuf(), image), core::Error);
  OIIO::ImageBuf not_finite = white_noise(16, 16, 10);
  const float nan[3] = {0.5f, std::numeric_limits<float>::quiet_NaN(), 0.5f};
  not_finite.setpixel(3, 4, nan);
  try {
    measure_quality(image, not_finite);
    FAIL() << "a NaN pixel was accepted";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("output"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(3, 4)"), std::string::npos) << e.what();
  }
}

TEST(QualityReport, SingleExemplarPatchIsUsedUniformly) {
  const QualityReport r = measure_quality(white_noise(7, 7, 11), white_noise(12, 12, 12));
  EXPECT_EQ(r.usage_entropy, 1.0);
  EXPECT_EQ(r.unused, 0.0);
}

TEST(QualityReport, ResultsDoNotDependOnThreadCount) {
  const OIIO::ImageBuf exemplar = white_noise(40, 40, 13);
  const OIIO::ImageBuf output = mosaic(exemplar, 72, 64, 12, 14, 2);
  QualityReport one;
  {
    tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    one = measure_quality(exemplar, output);
  }
  expect_same_figures(one, measure_quality(exemplar, output));
}

// Brute force over exactly representable values (multiples of 1/2: every sum of squared
// differences is exact in any order), so that ties are ties for any implementation:
// nearest neighbours by a strict `<` in index order, copy regions by flood fill.
struct BruteForce {
  double coherence = 0, completeness = 0, copy_fraction = 0, max_copy = 0, mean_region = 0;
  double usage_entropy = 0, unused = 0;
};

std::vector<float> patch_values(const OIIO::ImageBuf& image, int x0, int y0, int k) {
  std::vector<float> v;
  for (int y = y0; y < y0 + k; ++y) {
    for (int x = x0; x < x0 + k; ++x) {
      for (int c = 0; c < 3; ++c) v.push_back(testing::value(image, x, y, c));
    }
  }
  return v;
}

std::vector<std::vector<float>> all_patches(const OIIO::ImageBuf& image, int k) {
  std::vector<std::vector<float>> out;
  for (int y = 0; y + k <= image.spec().height; ++y) {
    for (int x = 0; x + k <= image.spec().width; ++x) out.push_back(patch_values(image, x, y, k));
  }
  return out;
}

std::pair<std::vector<int>, double> nearest(const std::vector<std::vector<float>>& queries,
                                            const std::vector<std::vector<float>>& candidates) {
  std::vector<int> index;
  double sum = 0;
  for (const auto& q : queries) {
    double best = std::numeric_limits<double>::infinity();
    int best_index = -1;
    for (size_t j = 0; j < candidates.size(); ++j) {
      double d = 0;
      for (size_t t = 0; t < q.size(); ++t) {
        const double e = static_cast<double>(q[t]) - static_cast<double>(candidates[j][t]);
        d += e * e;
      }
      if (d < best) {
        best = d;
        best_index = static_cast<int>(j);
      }
    }
    index.push_back(best_index);
    sum += best;
  }
  return {index, sum / static_cast<double>(queries.size() * queries[0].size())};
}

BruteForce brute_force(const OIIO::ImageBuf& exemplar, const OIIO::ImageBuf& output, int k) {
  const auto ep = all_patches(exemplar, k), op = all_patches(output, k);
  const int ew = exemplar.spec().width - k + 1;
  const int ow = output.spec().width - k + 1, oh = output.spec().height - k + 1;
  BruteForce b;
  const auto [nn, coherence] = nearest(op, ep);
  b.coherence = coherence;
  b.completeness = nearest(ep, op).second;
  auto offset = [&](int p) {
    return std::make_pair(nn[static_cast<size_t>(p)] / ew - p / ow,
                          nn[static_cast<size_t>(p)] % ew - p % ow);
  };
  std::vector<int> region(op.size(), -1), area;
  for (int start = 0; start < static_cast<int>(op.size()); ++start) {
    if (region[static_cast<size_t>(start)] >= 0) continue;
    const int id = static_cast<int>(area.size());
    area.push_back(0);
    std::vector<int> todo{start};
    region[static_cast<size_t>(start)] = id;
    while (!todo.empty()) {
      const int p = todo.back();
      todo.pop_back();
      ++area.back();
      const int x = p % ow, y = p / ow;
      const int next[4][2] = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
      for (const auto& n : next) {
        if (n[0] < 0 || n[0] >= ow || n[1] < 0 || n[1] >= oh) continue;
        const int q = n[1] * ow + n[0];
        if (region[static_cast<size_t>(q)] < 0 && offset(q) == offset(p)) {
          region[static_cast<size_t>(q)] = id;
          todo.push_back(q);
        }
      }
    }
  }
  double inside = 0, sum = 0;
  int largest = 0;
  for (const int r : region) {
    const int a = area[static_cast<size_t>(r)];
    if (a >= 256) inside += 1;
    sum += a;
    largest = std::max(largest, a);
  }
  const double n = static_cast<double>(op.size());
  b.copy_fraction = inside / n;
  b.max_copy = largest / n;
  b.mean_region = sum / n;
  std::vector<double> uses(ep.size(), 0);
  for (const int e : nn) uses[static_cast<size_t>(e)] += 1;
  double entropy = 0, unused = 0;
  for (const double u : uses) {
    if (u == 0) {
      unused += 1;
    } else {
      entropy -= u / n * std::log(u / n);
    }
  }
  b.usage_entropy = entropy / std::log(static_cast<double>(ep.size()));
  b.unused = unused / static_cast<double>(ep.size());
  return b;
}

/// Blocks of 0 / 0.5 / 1 (grey or one channel off): many equal patches and tied distances.
OIIO::ImageBuf blocky(int w, int h, int block, unsigned seed) {
  std::mt19937 rng(seed);
  OIIO::ImageBuf image = blank(w, h);
  for (int by = 0; by < h; by += block) {
    for (int bx = 0; bx < w; bx += block) {
      float v[3];
      v[0] = v[1] = v[2] = static_cast<float>(rng() % 3) * 0.5f;
      if (rng() % 4 == 0) v[rng() % 3] = static_cast<float>(rng() % 3) * 0.5f;
      for (int y = by; y < std::min(h, by + block); ++y) {
        for (int x = bx; x < std::min(w, bx + block); ++x) testing::set(image, x, y, v);
      }
    }
  }
  return image;
}

TEST(QualityReport, NearestNeighboursAreExactWithTiesToTheLowestIndex) {
  for (const int k : {3, 5, 7}) {
    const OIIO::ImageBuf exemplar = blocky(30, 26, 3, 20 + static_cast<unsigned>(k));
    const OIIO::ImageBuf output = mosaic(exemplar, 40, 36, 9, 30 + static_cast<unsigned>(k));
    QualityOptions options;
    options.patch = k;
    const QualityReport r = measure_quality(exemplar, output, options);
    const BruteForce b = brute_force(exemplar, output, k);
    EXPECT_DOUBLE_EQ(r.coherence, b.coherence) << "k " << k;
    EXPECT_DOUBLE_EQ(r.completeness, b.completeness) << "k " << k;
    EXPECT_EQ(r.copy_fraction, b.copy_fraction) << "k " << k;
    EXPECT_EQ(r.max_copy, b.max_copy) << "k " << k;
    EXPECT_EQ(r.mean_copy_region, b.mean_region) << "k " << k;
    EXPECT_DOUBLE_EQ(r.usage_entropy, b.usage_entropy) << "k " << k;
    EXPECT_EQ(r.unused, b.unused) << "k " << k;
  }
}

TEST(QualityReport, JsonCarriesTexmetricsKeys) {
  QualityReport r;
  r.coherence = 0.25;
  r.copy_fraction = 0.5;
  r.spectrum_distance = 0.125;
  r.patch = 5;
  const nlohmann::json j = r;
  for (const char* key : {"k", "coherence", "completeness", "copy_frac_16", "max_copy",
                          "mean_copy_region", "usage_entropy", "unused", "hist_w1", "spec_dist"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j.size(), 10u);
  EXPECT_EQ(j["k"], 5);
  EXPECT_EQ(j["coherence"], 0.25);
  EXPECT_EQ(j["copy_frac_16"], 0.5);
  EXPECT_EQ(j["spec_dist"], 0.125);
}

TEST(QualityReport, FigureDescriptionsHaveOneLinePerFigureSayingWhichWayIsBetter) {
  std::istringstream text(describe_quality_figures());
  std::vector<std::string> keys;
  for (std::string line; std::getline(text, line);) {
    keys.push_back(line.substr(0, line.find(' ')));
    if (keys.back() != "k") {
      EXPECT_TRUE(line.find("lower is better") != std::string::npos ||
                  line.find("higher is better") != std::string::npos)
          << line;
    }
    EXPECT_LE(line.size(), 100u) << line;
  }
  const std::vector<std::string> expected = {
      "k",        "coherence",        "completeness",  "copy_frac_16",
      "max_copy", "mean_copy_region", "usage_entropy", "unused",
      "hist_w1",  "spec_dist"};
  EXPECT_EQ(keys, expected);
}

}  // namespace
}  // namespace texgen::synthesis
