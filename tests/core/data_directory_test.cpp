// data_directory: found above the executable (the build tree's copy), or $TEXGEN_DATA_DIR.

#include "texgen/core/data_directory.hpp"

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "texgen/core/error.hpp"

namespace texgen::core {
namespace {

/// Sets $TEXGEN_DATA_DIR for one test and restores it after.
class DataDirectoryVariable {
 public:
  explicit DataDirectoryVariable(const std::string& value) {
    if (const char* old = std::getenv(kDataDirectoryVariable)) old_ = old;
    ::setenv(kDataDirectoryVariable, value.c_str(), 1);
  }
  ~DataDirectoryVariable() {
    if (old_) {
      ::setenv(kDataDirectoryVariable, old_->c_str(), 1);
    } else {
      ::unsetenv(kDataDirectoryVariable);
    }
  }

 private:
  std::optional<std::string> old_;
};

TEST(DataDirectoryTest, FoundAboveTheExecutableAsShareTexgen) {
  DataDirectoryVariable unset("");
  const std::filesystem::path folder = data_directory();
  EXPECT_EQ(folder.filename(), "texgen");
  EXPECT_EQ(folder.parent_path().filename(), "share");
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe");
  const std::string prefix = folder.parent_path().parent_path().string();
  EXPECT_EQ(executable.string().rfind(prefix, 0), 0u) << executable << " is not under " << prefix;
  EXPECT_TRUE(std::filesystem::is_directory(data_directory("presets/solid")));
}

TEST(DataDirectoryTest, TheEnvironmentVariableOverrides) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "texgen_data_directory_test";
  std::filesystem::create_directories(folder / "presets");
  DataDirectoryVariable set(folder.string());
  EXPECT_EQ(data_directory(), folder);
  EXPECT_EQ(data_directory("presets"), folder / "presets");
  std::filesystem::remove_all(folder);
}

TEST(DataDirectoryTest, AVariableThatIsNoFolderIsRefusedByName) {
  DataDirectoryVariable set("/nonexistent/texgen-data");
  try {
    data_directory();
    FAIL() << "a missing folder was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("TEXGEN_DATA_DIR=/nonexistent/texgen-data"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace texgen::core
