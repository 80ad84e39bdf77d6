// The batch's one-cell kernel (blocks whose lanes share a lattice cell: texture rows) gives every
// lane the bits of the general kernel. The single-point API never takes the one-cell kernel, so
// it is the reference; the SCALAR target (one lane, always one cell) is compared as well.

#include "../../procedural/src/noise_targets.h"  // the targets the library was built for

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hwy/targets.h"
#include "noise_test_support.h"

namespace texgen::procedural {
namespace {

using testing::bits;

/// Rows of a texture on the plane z = `z`: `width` pixels per row, pixel centres over
/// [x0, x0 + extent) x [y0, y0 + extent).
testing::Points texture_rows(std::size_t width, std::size_t rows, double x0, double y0,
                             double extent, double z) {
  testing::Points p;
  for (auto& a : p.axis) a.reserve(width * rows);
  for (std::size_t j = 0; j < rows; ++j) {
    for (std::size_t i = 0; i < width; ++i) {
      p.axis[0].push_back(x0 +
                          (static_cast<double>(i) + 0.5) / static_cast<double>(width) * extent);
      p.axis[1].push_back(y0 +
                          (static_cast<double>(j) + 0.5) / static_cast<double>(width) * extent);
      p.axis[2].push_back(z);
      p.axis[3].push_back(0.0);
    }
  }
  return p;
}

/// The 3D specs the one-cell kernel takes (and two it must leave alone).
std::vector<NoiseSpec> one_cell_specs() {
  std::vector<NoiseSpec> specs;
  NoiseSpec fbm;
  fbm.basis.dimensions = 3;
  fbm.basis.seed = 0x1234567890ABCDEFull;
  fbm.fractal.frequency = 4.0;
  fbm.fractal.octaves = 4.5;
  specs.push_back(fbm);
  NoiseSpec ridged = fbm;
  ridged.fractal.kind = Fractal::ridged;
  ridged.fractal.lacunarity = 1.93;
  specs.push_back(ridged);
  NoiseSpec turbulence = fbm;
  turbulence.fractal.kind = Fractal::turbulence;
  turbulence.basis.seed = 1ull << 40;
  specs.push_back(turbulence);
  NoiseSpec warped = fbm;
  warped.warp.amplitude = 0.3;
  specs.push_back(warped);
  NoiseSpec periodic = fbm;
  periodic.basis.period = {4, 4, 4, 0};
  specs.push_back(periodic);
  return specs;
}

/// Batch bits (value and gradient, and value alone) equal the single-point API's at every point.
void expect_batch_equals_single_points(const NoiseSpec& spec, const testing::Points& points,
                                       const char* what) {
  const auto batch = testing::run_batch(spec, points.batch(), true);
  const auto values = testing::run_batch(spec, points.batch(), false);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const glm::dvec4 p(points.axis[0][i], points.axis[1][i], points.axis[2][i], points.axis[3][i]);
    const NoiseSample single =
        evaluate(spec, p, points.footprint.empty() ? 0.0f : points.footprint[i]);
    ASSERT_EQ(bits(single.value), bits(batch.value[i])) << what << " point " << i;
    ASSERT_EQ(bits(single.value), bits(values.value[i])) << what << " value alone, point " << i;
    for (int a = 0; a < 3; ++a) {
      ASSERT_EQ(bits(single.gradient[a]), bits(batch.gradient[a][i]))
          << what << " point " << i << " axis " << a;
    }
  }
}

/// Fraction of aligned 16-point blocks of `points` whose x lies in one lattice cell at
/// `frequency` (y and z are the same along a row): how often the data offers the kernel work.
double one_cell_block_fraction(const testing::Points& points, double frequency) {
  std::size_t blocks = 0, shared = 0;
  for (std::size_t first = 0; first + 16 <= points.size(); first += 16, ++blocks) {
    bool same = points.axis[1][first] == points.axis[1][first + 15];
    for (std::size_t i = first; i < first + 16 && same; ++i) {
      same = std::floor(points.axis[0][i] * frequency) ==
             std::floor(points.axis[0][first] * frequency);
    }
    shared += same ? 1 : 0;
  }
  return static_cast<double>(shared) / static_cast<double>(blocks);
}

TEST(NoiseOneCell, TextureRowsGiveTheGeneralKernelsBits) {
  const auto points = texture_rows(256, 6, 0.0, 0.0, 1.0, 0.37);
  // At 4 cells per unit a cell is 64 pixels wide: the data must offer one-cell blocks.
  EXPECT_GT(one_cell_block_fraction(points, 4.0), 0.9);
  for (const NoiseSpec& spec : one_cell_specs()) {
    expect_batch_equals_single_points(spec, points, "rows");
  }
  // Band-limited: a pixel's footprint fades the last octaves (a kernel with footprints).
  auto filtered = points;
  filtered.footprint.assign(points.size(), 1.0f / 64.0f);
  for (const NoiseSpec& spec : one_cell_specs()) {
    expect_batch_equals_single_points(spec, filtered, "footprint");
  }
}

TEST(NoiseOneCell, BlocksStraddlingCellsAndShiftedBatchesGiveTheSameBits) {
  // 100 pixels per row: blocks start anywhere in a cell and straddle cell faces and rows.
  const auto points = texture_rows(100, 5, -3.7, 2.2, 0.5, -1.25);
  EXPECT_GT(one_cell_block_fraction(points, 4.0), 0.3);
  for (const NoiseSpec& spec : one_cell_specs()) {
    const auto whole = testing::run_batch(spec, points.batch(), true);
    for (std::size_t offset : {3u, 9u, 16u}) {
      const auto shifted = testing::run_batch(spec, points.batch(offset), true);
      for (std::size_t i = offset; i < points.size(); ++i) {
        ASSERT_EQ(bits(whole.value[i]), bits(shifted.value[i - offset])) << offset << " " << i;
        ASSERT_EQ(bits(whole.gradient[0][i]), bits(shifted.gradient[0][i - offset]));
      }
    }
    expect_batch_equals_single_points(spec, points, "straddling");
  }
}

TEST(NoiseOneCell, RowsWalkedBackwardsSkippingCellsOrSwitchingPlanes) {
  // The lane-uniform kernel keeps one x side when a block moves one cell left or right: walk
  // rows right to left, in strides that skip cells, and alternate planes between blocks.
  const auto row = texture_rows(512, 2, -1.3, 0.6, 2.0, 0.8);
  testing::Points backwards, strided, planes;
  for (std::size_t i = row.size(); i-- > 0;) {
    for (int a = 0; a < 4; ++a) backwards.axis[a].push_back(row.axis[a][i]);
  }
  for (std::size_t stride : {3u, 7u, 40u}) {
    for (std::size_t i = 0; i < row.size(); i += stride) {
      for (int a = 0; a < 4; ++a) strided.axis[a].push_back(row.axis[a][i]);
    }
  }
  for (std::size_t i = 0; i < row.size(); ++i) {
    for (int a = 0; a < 4; ++a) planes.axis[a].push_back(row.axis[a][i]);
    planes.axis[2].back() = (i / 16) % 2 == 0 ? 0.8 : -2.4;
  }
  EXPECT_GT(one_cell_block_fraction(backwards, 4.0), 0.5);
  for (const NoiseSpec& spec : one_cell_specs()) {
    expect_batch_equals_single_points(spec, backwards, "backwards");
    expect_batch_equals_single_points(spec, strided, "strided");
    expect_batch_equals_single_points(spec, planes, "planes");
  }
}

TEST(NoiseOneCell, LatticeFacesRoundingAndFarCoordinates) {
  NoiseSpec spec = one_cell_specs()[0];
  spec.fractal.frequency = 1.0;
  const double below_one = std::nextafter(1.0, 0.0);  // its fraction rounds to 1.0f
  for (const double base : {0.0, -0.0, 3.0, -5.0, 1e9, -1e9 - 0.25, 123456789.0}) {
    testing::Points p;
    for (int i = 0; i < 48; ++i) {
      // Lanes exactly on lattice faces, just below them (fraction rounds up to 1), inside.
      const double x = i % 3 == 0   ? base + std::floor(i / 16.0)
                       : i % 3 == 1 ? base + below_one
                                    : base + 0.001 * i;
      p.axis[0].push_back(x);
      p.axis[1].push_back(i < 32 ? base : base + below_one);  // uniform y, then uniform 1 - ulp
      p.axis[2].push_back(-0.0);
      p.axis[3].push_back(0.0);
    }
    expect_batch_equals_single_points(spec, p, "faces");
    // All lanes at one point: every axis is lane-uniform except x, which is constant too.
    testing::Points same;
    for (auto& a : same.axis) a.assign(32, base + 0.5);
    expect_batch_equals_single_points(spec, same, "one point");
  }
}

TEST(NoiseOneCell, NonFiniteLanesStayInTheirLanes) {
  NoiseSpec spec = one_cell_specs()[0];
  auto points = texture_rows(64, 1, 0.0, 0.0, 0.25, 0.5);
  const auto clean = testing::run_batch(spec, points.batch(), true);
  points.axis[0][0] = std::numeric_limits<double>::quiet_NaN();
  points.axis[0][17] = std::numeric_limits<double>::infinity();
  const auto dirty = testing::run_batch(spec, points.batch(), true);
  EXPECT_TRUE(std::isnan(dirty.value[0]));
  EXPECT_TRUE(std::isnan(dirty.value[17]));
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i == 0 || i == 17) continue;
    ASSERT_EQ(bits(clean.value[i]), bits(dirty.value[i])) << i;
  }
}

TEST(NoiseOneCell, EveryHighwayTargetGivesTheSameBitsOnTextureRows) {
  const auto points = texture_rows(128, 3, 0.25, -0.5, 1.0, 0.0);
  const auto specs = one_cell_specs();
  std::vector<testing::BatchResult> reference;
  for (const NoiseSpec& spec : specs)
    reference.push_back(testing::run_batch(spec, points.batch(), true));
  for (const std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
    hwy::SetSupportedTargetsForTest(target);
    for (std::size_t s = 0; s < specs.size(); ++s) {
      const auto r = testing::run_batch(specs[s], points.batch(), true);
      for (std::size_t i = 0; i < points.size(); ++i) {
        ASSERT_EQ(bits(r.value[i]), bits(reference[s].value[i]))
            << hwy::TargetName(target) << " spec " << s << " point " << i;
        for (int a = 0; a < 3; ++a) {
          ASSERT_EQ(bits(r.gradient[a][i]), bits(reference[s].gradient[a][i]))
              << hwy::TargetName(target) << " spec " << s << " point " << i;
        }
      }
    }
  }
  hwy::SetSupportedTargetsForTest(0);
}

}  // namespace
}  // namespace texgen::procedural
