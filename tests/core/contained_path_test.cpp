// stays_inside_folder: relative names that stay put pass, every way out is caught lexically.

#include "texgen/core/contained_path.hpp"

#include <gtest/gtest.h>

namespace texgen::core {
namespace {

TEST(ContainedPath, NamesInsideTheFolderStay) {
  for (const char* name : {"a.png", "maps/a.png", "./a.png", "maps/../a.png", "a..b.png"}) {
    EXPECT_TRUE(stays_inside_folder(name)) << name;
  }
}

TEST(ContainedPath, AbsoluteAndUpwardNamesLeave) {
  for (const char* name :
       {"", ".", "/etc/passwd", "../x.png", "..", "maps/../../x.png", "a/../..", "//host/x"}) {
    EXPECT_FALSE(stays_inside_folder(name)) << name;
  }
}

}  // namespace
}  // namespace texgen::core
