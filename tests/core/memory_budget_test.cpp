// require_memory / require_image_memory: what fits passes, what cannot fit is refused with
// the figure it would need.

#include "texgen/core/memory_budget.hpp"

#include <gtest/gtest.h>

#include "texgen/core/error.hpp"

namespace texgen::core {
namespace {

TEST(MemoryBudget, MachineMemoryIsKnownHere) {
  EXPECT_GT(machine_memory_bytes(), 0u);
}

TEST(MemoryBudget, FiguresAreShort) {
  EXPECT_EQ(memory_text(512.0L), "512 B");
  EXPECT_EQ(memory_text(1536.0L), "1.5 KiB");
  EXPECT_EQ(memory_text(100000.0L * 100000.0L * 16.0L), "149.0 GiB");
}

TEST(MemoryBudget, WhatFitsPassesAndWhatCannotIsRefusedWithTheFigure) {
  EXPECT_NO_THROW(require_memory("small", "a few bytes", 64.0L));
  EXPECT_NO_THROW(require_image_memory("tile.png", 256, 256, 1, 4));
  EXPECT_NO_THROW(require_image_memory("empty.png", 0, 0, 0, 0));
  try {
    // 2^31 x 2^31 x 4 channels: 2^66 bytes, more than any machine.
    require_image_memory("huge.png", 2147483647, 2147483647, 1, 4);
    FAIL() << "accepted";
  } catch (const Error& error) {
    EXPECT_EQ(error.subject(), "huge.png");
    EXPECT_NE(error.reason().find("2147483647x2147483647 pixels of 4 channels"), std::string::npos)
        << error.reason();
    EXPECT_NE(error.reason().find("64.0 EiB"), std::string::npos) << error.reason();
    EXPECT_NE(error.reason().find("this machine has"), std::string::npos) << error.reason();
  }
}

TEST(MemoryBudget, LimitSizesParseWithBinaryUnitsAndBadOnesAreRefused) {
  EXPECT_EQ(parse_memory_size("2G"), 2ull << 30);
  EXPECT_EQ(parse_memory_size("512M"), 512ull << 20);
  EXPECT_EQ(parse_memory_size("512mb"), 512ull << 20);
  EXPECT_EQ(parse_memory_size("1.5GiB"), 3ull << 29);
  EXPECT_EQ(parse_memory_size("2048k"), 2ull << 20);
  EXPECT_EQ(parse_memory_size("800000000"), 800000000ull);
  for (const char* bad : {"", "G", "-2G", "2X", "2 G", "64k", "nan", "1e30", "0"}) {
    EXPECT_THROW(parse_memory_size(bad), Error) << bad;
  }
}

TEST(MemoryBudget, OverTheLimitIsRefusedWithBothFiguresAndTheHint) {
  EXPECT_NO_THROW(require_within_memory_limit("job", 1e9L, 0, "hint"));  // 0: no limit
  EXPECT_NO_THROW(require_within_memory_limit("job", 1e9L, 2ull << 30, "hint"));
  try {
    require_within_memory_limit("texgen solid --size 16384", 5.2L * (1ull << 30), 2ull << 30,
                                "use --size 8192 or raise --max-memory");
    FAIL() << "accepted";
  } catch (const Error& error) {
    EXPECT_EQ(std::string(error.what()),
              "texgen solid --size 16384 (would need about 5.2 GiB, over --max-memory 2.0 GiB; "
              "use --size 8192 or raise --max-memory)");
  }
}

TEST(MemoryBudget, TextureSetEstimateGrowsWithThePixelsAndKeepsTheProgramAllowance) {
  EXPECT_GE(texture_set_peak_bytes(1, 1), kProgramBaseBytes);
  EXPECT_NEAR(static_cast<double>(texture_set_peak_bytes(2048, 2048) - kProgramBaseBytes),
              4.0 * static_cast<double>(texture_set_peak_bytes(1024, 1024) - kProgramBaseBytes),
              1.0);
}

TEST(MemoryBudget, StreamedSetEstimateGrowsWithTheWidthAndThreadsOnly) {
  const auto extra = [](long double width, long double height, int threads) {
    return static_cast<double>(streamed_texture_set_peak_bytes(width, height, threads) -
                               kProgramBaseBytes);
  };
  EXPECT_GT(extra(1, 1, 1), 0.0);
  // Bands of 65536 texels up to 8192 wide: the height and the width up to there do not count.
  EXPECT_DOUBLE_EQ(extra(2048, 2048, 2), extra(8192, 8192, 2));
  EXPECT_DOUBLE_EQ(extra(8192, 100, 2), extra(8192, 30000, 2));
  // Wider images have bands of 8 rows: twice the width, twice the bands' bytes.
  EXPECT_DOUBLE_EQ(extra(32768, 32768, 2), 2.0 * extra(16384, 16384, 2));
  // 2 x threads + 2 bands in flight.
  EXPECT_DOUBLE_EQ(extra(8192, 8192, 4) / extra(8192, 8192, 1), 10.0 / 4.0);
  // An image smaller than a band holds just itself per band.
  EXPECT_DOUBLE_EQ(extra(16, 16, 1), 4.0 * 16 * 16 * 56);
}

}  // namespace
}  // namespace texgen::core
