// Bit-identical results: single point vs batch, any batch split, every compiled Highway
// target; and a golden hash that catches any accidental change of the function.

#include "../../procedural/src/noise_targets.h"  // the targets the library was built for

#include <gtest/gtest.h>

#include <thread>

#include "hwy/targets.h"
#include "noise_test_support.h"

namespace texgen::procedural {
namespace {

using testing::bits;
using testing::describe;

std::vector<NoiseSpec> representative_specs() {
  std::vector<NoiseSpec> specs;
  for (const BasisParams& basis : testing::all_bases()) {
    if (basis.kind == Basis::cellular && basis.feature == CellFeature::f2) continue;
    NoiseSpec spec;
    spec.basis = basis;
    spec.fractal.octaves = 3.3;
    specs.push_back(spec);
  }
  NoiseSpec warped;
  warped.fractal.kind = Fractal::ridged;
  warped.warp.amplitude = 0.5;
  specs.push_back(warped);
  NoiseSpec turbulent;
  turbulent.fractal.kind = Fractal::turbulence;
  turbulent.basis.period = {4, 4, 4, 0};
  specs.push_back(turbulent);
  return specs;
}

testing::Points test_points() {
  auto points = testing::random_points(203, -20, 20, 5);
  points.footprint.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    points.footprint[i] = 0.002f * static_cast<float>(i % 50);
  return points;
}

TEST(NoiseDeterminism, SinglePointEqualsBatch) {
  const auto points = test_points();
  for (const NoiseSpec& spec : representative_specs()) {
    const auto r = testing::run_batch(spec, points.batch(), true);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const glm::dvec4 p(points.axis[0][i], points.axis[1][i], points.axis[2][i],
                         points.axis[3][i]);
      const NoiseSample s = evaluate(spec, p, points.footprint[i]);
      ASSERT_EQ(bits(s.value), bits(r.value[i])) << describe(spec.basis) << " point " << i;
      for (int a = 0; a < spec.basis.dimensions; ++a) {
        ASSERT_EQ(bits(s.gradient[a]), bits(r.gradient[a][i])) << describe(spec.basis);
      }
    }
  }
}

// The single-point kernel spreads octaves over lanes, up to 8 per pass: more octaves take
// several passes (and fractional counts a partial last one) and must still match the batch.
TEST(NoiseDeterminism, SinglePointEqualsBatchBeyondOnePassOfOctaves) {
  const auto points = test_points();
  for (const double octaves : {8.0, 9.0, 12.5, 17.0, 24.0}) {
    for (const Fractal kind : {Fractal::fbm, Fractal::ridged}) {
      NoiseSpec spec;
      spec.fractal.kind = kind;
      spec.fractal.octaves = octaves;
      spec.warp.amplitude = octaves > 16.0 ? 0.25 : 0.0;
      const auto r = testing::run_batch(spec, points.batch(), true);
      for (std::size_t i = 0; i < points.size(); ++i) {
        const glm::dvec4 p(points.axis[0][i], points.axis[1][i], points.axis[2][i],
                           points.axis[3][i]);
        const NoiseSample s = evaluate(spec, p, points.footprint[i]);
        ASSERT_EQ(bits(s.value), bits(r.value[i])) << octaves << " octaves, point " << i;
        for (int a = 0; a < spec.basis.dimensions; ++a) {
          ASSERT_EQ(bits(s.gradient[a]), bits(r.gradient[a][i])) << octaves << " octaves";
        }
      }
    }
  }
}

// The free functions reuse the last plan while the spec is the same; a changed spec must be
// planned afresh, and going back to the first spec must give its bits again.
TEST(NoiseDeterminism, FreeFunctionsReplanWhenTheSpecChanges) {
  const auto points = test_points();
  NoiseSpec first;
  first.fractal.octaves = 4;
  NoiseSpec second = first;
  second.basis.seed = first.basis.seed + 1;
  const auto a1 = testing::run_batch(first, points.batch(), false);
  const auto b = testing::run_batch(second, points.batch(), false);
  const auto a2 = testing::run_batch(first, points.batch(), false);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    ASSERT_EQ(bits(a1.value[i]), bits(a2.value[i])) << i;
    differing += bits(a1.value[i]) != bits(b.value[i]) ? 1 : 0;
  }
  EXPECT_GT(differing, points.size() / 2);
  for (std::size_t i = 0; i < 16; ++i) {
    const glm::dvec4 p(points.axis[0][i], points.axis[1][i], points.axis[2][i], points.axis[3][i]);
    EXPECT_EQ(bits(evaluate(second, p, points.footprint[i]).value), bits(b.value[i])) << i;
  }
}

TEST(NoiseDeterminism, PlannedNoiseObjectEqualsTheFreeFunctions) {
  const auto points = test_points();
  for (const NoiseSpec& spec : representative_specs()) {
    const Noise noise(spec);
    const auto r = testing::run_batch(spec, points.batch(), true);
    std::vector<float> value(points.size());
    noise.evaluate(points.batch(), SampleBatch{value.data(), {}});
    for (std::size_t i = 0; i < points.size(); ++i) {
      ASSERT_EQ(bits(value[i]), bits(r.value[i])) << describe(spec.basis) << " point " << i;
      const glm::dvec4 p(points.axis[0][i], points.axis[1][i], points.axis[2][i],
                         points.axis[3][i]);
      const NoiseSample planned = noise.evaluate(p, points.footprint[i]);
      const NoiseSample free = evaluate(spec, p, points.footprint[i]);
      ASSERT_EQ(bits(planned.value), bits(free.value)) << describe(spec.basis);
      for (int a = 0; a < spec.basis.dimensions; ++a) {
        ASSERT_EQ(bits(planned.gradient[a]), bits(free.gradient[a])) << describe(spec.basis);
      }
    }
  }
}

TEST(NoiseDeterminism, InvalidSpecIsRefusedWhenPlanned) {
  NoiseSpec spec;
  spec.fractal.gain = 2.0;
  EXPECT_THROW(Noise{spec}, std::invalid_argument);
}

TEST(NoiseDeterminism, ValueOnlyEqualsValueOfValueAndGradient) {
  const auto points = test_points();
  for (const NoiseSpec& spec : representative_specs()) {
    const auto with = testing::run_batch(spec, points.batch(), true);
    const auto without = testing::run_batch(spec, points.batch(), false);
    for (std::size_t i = 0; i < points.size(); ++i) {
      ASSERT_EQ(bits(with.value[i]), bits(without.value[i])) << describe(spec.basis);
    }
  }
}

TEST(NoiseDeterminism, BatchSplitDoesNotMatter) {
  const auto points = test_points();
  for (const NoiseSpec& spec : representative_specs()) {
    const auto whole = testing::run_batch(spec, points.batch(), true);
    for (std::size_t cut : {1u, 7u, 16u, 33u}) {
      const auto head = testing::run_batch(spec, points.batch(0, cut), true);
      const auto tail = testing::run_batch(spec, points.batch(cut), true);
      for (std::size_t i = 0; i < points.size(); ++i) {
        const auto& part = i < cut ? head : tail;
        const std::size_t j = i < cut ? i : i - cut;
        ASSERT_EQ(bits(whole.value[i]), bits(part.value[j]))
            << describe(spec.basis) << " cut " << cut;
        ASSERT_EQ(bits(whole.gradient[0][i]), bits(part.gradient[0][j])) << describe(spec.basis);
      }
    }
  }
}

TEST(NoiseDeterminism, NullFootprintEqualsZeroFootprint) {
  auto points = test_points();
  std::fill(points.footprint.begin(), points.footprint.end(), 0.0f);
  NoiseSpec spec;
  spec.fractal.octaves = 6.5;
  const auto zero = testing::run_batch(spec, points.batch(), true);
  points.footprint.clear();
  const auto null = testing::run_batch(spec, points.batch(), true);
  for (std::size_t i = 0; i < points.size(); ++i) {
    ASSERT_EQ(bits(zero.value[i]), bits(null.value[i]));
    ASSERT_EQ(bits(zero.gradient[1][i]), bits(null.gradient[1][i]));
  }
}

TEST(NoiseDeterminism, EveryHighwayTargetGivesTheSameBits) {
  const auto points = test_points();
  const auto targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_FALSE(targets.empty());
  const auto specs = representative_specs();
  std::vector<testing::BatchResult> reference;
  for (const NoiseSpec& spec : specs)
    reference.push_back(testing::run_batch(spec, points.batch(), true));
  for (const std::int64_t target : targets) {
    hwy::SetSupportedTargetsForTest(target);
    EXPECT_EQ(active_simd_target(), hwy::TargetName(target));
    for (std::size_t s = 0; s < specs.size(); ++s) {
      const auto r = testing::run_batch(specs[s], points.batch(), true);
      const NoiseSample single = evaluate(
          specs[s],
          glm::dvec4(points.axis[0][5], points.axis[1][5], points.axis[2][5], points.axis[3][5]),
          points.footprint[5]);
      EXPECT_EQ(bits(single.value), bits(reference[s].value[5])) << hwy::TargetName(target);
      for (std::size_t i = 0; i < points.size(); ++i) {
        ASSERT_EQ(bits(r.value[i]), bits(reference[s].value[i]))
            << hwy::TargetName(target) << " " << describe(specs[s].basis) << " point " << i;
        for (int a = 0; a < specs[s].basis.dimensions; ++a) {
          ASSERT_EQ(bits(r.gradient[a][i]), bits(reference[s].gradient[a][i]))
              << hwy::TargetName(target) << " " << describe(specs[s].basis);
        }
      }
    }
  }
  hwy::SetSupportedTargetsForTest(0);
}

TEST(NoiseDeterminism, GoldenHashOfAnFbmGrid) {
  // Pinned: any change to hashing, gradients, fades or the fractal sum changes this. If the
  // change is intended, update the constant (and say so: saved textures change).
  NoiseSpec spec;
  spec.basis.seed = 2024;
  spec.fractal.octaves = 5;
  std::vector<float> values;
  for (int j = 0; j < 32; ++j) {
    for (int i = 0; i < 32; ++i) {
      values.push_back(evaluate(spec, glm::dvec4(i * 0.173 - 2.0, j * 0.219 + 5.0, 0.37, 0)).value);
    }
  }
  EXPECT_EQ(testing::fnv1a(values), 0x9b936d5860417ef6ull) << std::hex << testing::fnv1a(values);
}

TEST(NoiseDeterminism, ConcurrentCallsGiveTheSameBits) {
  const auto points = test_points();
  NoiseSpec spec;
  spec.warp.amplitude = 0.4;
  const auto reference = testing::run_batch(spec, points.batch(), true);
  std::vector<testing::BatchResult> results(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < results.size(); ++t) {
    threads.emplace_back([&, t] {
      for (int repeat = 0; repeat < 20; ++repeat) {
        results[t] = testing::run_batch(spec, points.batch(), true);
      }
    });
  }
  for (auto& thread : threads) thread.join();
  for (const auto& r : results) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      ASSERT_EQ(bits(r.value[i]), bits(reference.value[i]));
      ASSERT_EQ(bits(r.gradient[0][i]), bits(reference.gradient[0][i]));
    }
  }
}

TEST(NoiseDeterminism, SeedsDecorrelate) {
  NoiseSpec a;
  NoiseSpec b;
  b.basis.seed = 1;
  const glm::dvec4 p(0.3, 0.4, 0.5, 0);
  EXPECT_NE(evaluate(a, p).value, evaluate(b, p).value);
  NoiseSpec high = a;
  high.basis.seed = 1ull << 40;  // seeds differing only in the high word differ too
  EXPECT_NE(evaluate(a, p).value, evaluate(high, p).value);
}

}  // namespace
}  // namespace texgen::procedural
