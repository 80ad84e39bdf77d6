// Whole-or-nothing text files: written and replaced atomically, refused with no leftovers.

#include "texgen/core/text_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "texgen/core/error.hpp"

namespace texgen::core {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("texgen_text_file_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

TEST(TextFile, WritesAndReplacesLeavingOnlyTheTarget) {
  const fs::path dir = scratch("replace");
  write_text_file_atomically(dir / "a.json", "first\n");
  write_text_file_atomically(dir / "a.json", "second\n");
  EXPECT_EQ(read(dir / "a.json"), "second\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
  fs::remove_all(dir);
}

TEST(TextFile, MissingFolderOrFolderTargetIsRefused) {
  const fs::path dir = scratch("refuse");
  EXPECT_THROW(require_writable_destination(dir / "missing" / "a.json"), Error);
  EXPECT_THROW(require_writable_destination(dir), Error);
  EXPECT_NO_THROW(require_writable_destination(dir / "a.json"));
  fs::create_directories(dir / "taken");
  EXPECT_THROW(write_text_file_atomically(dir / "taken", "x"), Error);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1)
      << "only the folder that was in the way";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace texgen::core
