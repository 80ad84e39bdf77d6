// Progress: counting, and silence when stderr is not a terminal.

#include "texgen/core/progress.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace texgen::core {
namespace {

TEST(Progress, CountsUnitsFromManyThreads) {
  Progress progress("work", 4000, false);
  std::vector<std::thread> workers;
  for (int t = 0; t < 4; ++t) {
    workers.emplace_back([&progress] {
      for (int i = 0; i < 1000; ++i) {
        progress.advance(1);
      }
    });
  }
  for (std::thread& worker : workers) {
    worker.join();
  }
  EXPECT_EQ(progress.done(), 4000u);
}

TEST(Progress, PrintsNothingWhenStderrIsNotATerminal) {
  ::testing::internal::CaptureStderr();  // stderr becomes a file
  {
    Progress progress("work", 10, true);
    for (int i = 0; i < 10; ++i) {
      progress.advance(1);
    }
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

TEST(Progress, SilentIsSharedAndAcceptsWork) {
  Progress& silent = Progress::silent();
  EXPECT_EQ(&silent, &Progress::silent());
  const std::size_t before = silent.done();
  silent.advance(3);
  EXPECT_EQ(silent.done(), before + 3);
}

}  // namespace
}  // namespace texgen::core
