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

}  // namespace
}  // namespace texgen::core
