#include "texgen/synthesis/plane/synthesize.hpp"

#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "../synthesis_test_images.hpp"
#include "texgen/core/error.hpp"
#include "texgen/synthesis/quality/quality_report.hpp"
#include "texgen/synthesis/transfer/synthesized_maps.hpp"

namespace texgen::synthesis {
namespace {

PlaneOptions small_options(int width, int height, std::uint64_t seed = 3) {
  PlaneOptions options;
  options.width = width;
  options.height = height;
  options.seed = seed;
  return options;
}

PlaneSynthesis run(const Exemplar& exemplar, const PlaneOptions& options, int threads) {
  PlaneSynthesis result;
  tbb::task_arena arena(threads);
  arena.execute([&] { result = synthesize_plane(exemplar, options, core::Progress::silent()); });
  return result;
}

TEST(PlaneSynthesis, EveryCoordinateLiesInsideTheExemplar) {
  const Exemplar exemplar = testing::blob_exemplar(41, 33);
  const PlaneSynthesis result = run(exemplar, small_options(70, 52), 2);
  ASSERT_EQ(result.map.width, 70);
  ASSERT_EQ(result.map.height, 52);
  ASSERT_EQ(result.map.texel.size(), 70u * 52u);
  for (const glm::ivec2 t : result.map.texel) {
    ASSERT_GE(t.x, 0);
    ASSERT_GE(t.y, 0);
    ASSERT_LT(t.x, 41);
    ASSERT_LT(t.y, 33);
  }
}

TEST(PlaneSynthesis, SameSeedGivesTheSameMapAtOneAndTwoThreads) {
  const Exemplar exemplar = testing::blob_exemplar(48, 48);
  const PlaneOptions options = small_options(96, 80, 11);
  const PlaneSynthesis one = run(exemplar, options, 1), two = run(exemplar, options, 2);
  EXPECT_EQ(one.map.texel, two.map.texel);
  const PlaneSynthesis other = run(exemplar, small_options(96, 80, 12), 2);
  EXPECT_NE(one.map.texel, other.map.texel) << "the seed changes nothing";
}

TEST(PlaneSynthesis, ResultIsCoherentWithoutBeingAPlainCopy) {
  const Exemplar exemplar = testing::blob_exemplar(64, 64);
  const PlaneSynthesis result = run(exemplar, small_options(128, 128), 2);
  const QualityReport synthesised =
      measure_quality(exemplar.color, transfer_maps(exemplar, result.map).color);
  // The same texels, shuffled: what a synthesis that matched nothing would give.
  CoordinateMap shuffled = result.map;
  for (std::size_t i = 0; i < shuffled.texel.size(); ++i)
    shuffled.texel[i] = result.map.texel[(i * 7919) % shuffled.texel.size()];
  const QualityReport noise =
      measure_quality(exemplar.color, transfer_maps(exemplar, shuffled).color);
  EXPECT_LT(synthesised.coherence, 0.25 * noise.coherence);
  EXPECT_LT(synthesised.copy_fraction, 0.9) << "a collage of large verbatim copies";
}

TEST(PlaneSynthesis, PeriodicResultIsAsCoherentAcrossItsEdgesAsInside) {
  const Exemplar exemplar = testing::blob_exemplar(48, 48);
  const PlaneSynthesis result = run(exemplar, small_options(96, 96), 2);
  const OIIO::ImageBuf color = transfer_maps(exemplar, result.map).color;
  // Rolled by half a period, the former edges run through the middle.
  const OIIO::ImageBuf rolled = OIIO::ImageBufAlgo::circular_shift(color, 48, 48);
  const double inside = measure_quality(exemplar.color, color).coherence;
  const double across = measure_quality(exemplar.color, rolled).coherence;
  EXPECT_LT(across, 1.3 * inside + 1e-5) << "the edges do not meet";
}

TEST(PlaneSynthesis, ExemplarSmallerThanTheNeighbourhoodIsRefused) {
  const Exemplar exemplar = testing::blob_exemplar(6, 20);
  try {
    run(exemplar, small_options(32, 32), 1);
    FAIL() << "a 6x20 exemplar was accepted for 7x7 neighbourhoods";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("smaller than the 7x7"), std::string::npos) << e.what();
  }
}

TEST(PlaneSynthesis, OptionsOutOfRangeAreRefusedNamingThem) {
  const Exemplar exemplar = testing::blob_exemplar(32, 32);
  PlaneOptions even = small_options(32, 32);
  even.neighbourhood = 6;
  EXPECT_THROW(check_plane_options(exemplar, even), core::Error);
  PlaneOptions huge = small_options(100000, 32);
  try {
    check_plane_options(exemplar, huge);
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("width"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace texgen::synthesis
