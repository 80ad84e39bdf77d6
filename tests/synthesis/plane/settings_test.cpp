// `--set` synthesis settings (synthesis::apply_settings): whole numbers beyond an int are
// refused, not cast (set_fuzz finding).

#include "texgen/synthesis/plane/settings.hpp"

#include <gtest/gtest.h>

#include <string>

#include "texgen/core/error.hpp"

namespace texgen::synthesis {
namespace {

std::string refusal(const nlohmann::json& values) {
  try {
    (void)apply_settings({}, values);
  } catch (const core::Error& error) {
    return error.what();
  }
  return "";
}

// `levels=2222222222222222223` was cast from a double to int: undefined behaviour (UBSan's
// float-cast-overflow), whatever value the cast then gave.
TEST(SynthesisSettings, WholeNumbersBeyondAnIntAreRefusedNotCast) {
  for (const char* key : {"neighbourhood", "levels", "iterations", "jitter", "jitter_block"}) {
    for (const nlohmann::json& value :
         {nlohmann::json(2222222222222222223ull), nlohmann::json(-3000000000ll)}) {
      const std::string line = refusal({{key, value}});
      EXPECT_NE(line.find(std::string("--set ") + key), std::string::npos) << line;
      EXPECT_NE(line.find("out of range"), std::string::npos) << line;
    }
  }
  EXPECT_EQ(apply_settings({}, {{"levels", 3}}).plane.levels, 3);
}

}  // namespace
}  // namespace texgen::synthesis
