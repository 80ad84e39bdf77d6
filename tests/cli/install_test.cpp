// `cmake --install` and the .deb: texgen runs from an installed (and moved) prefix, finding
// its presets under share/texgen, with nothing pointing back into the source or build tree.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli_test_support.hpp"

namespace texgen::cli {
namespace {

namespace fs = std::filesystem;
using testing::quoted;
using testing::read_text;

/// The build tree the tested binary belongs to: <build>/tools/texgen.
fs::path build_tree() {
  return fs::path(TEXGEN_EXE).parent_path().parent_path();
}

/// Runs `command` through /bin/sh with TEXGEN_DATA_DIR unset; returns its exit status and
/// leaves stdout + stderr in `log`.
int shell(const std::string& command, const fs::path& log) {
  const std::string line =
      "env -u TEXGEN_DATA_DIR sh -c " + quoted(command) + " >" + quoted(log.string()) + " 2>&1";
  const int status = std::system(line.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Runs presets, batch and stitch with the texgen in `bin`, in `work`.
void expect_installed_texgen_works(const fs::path& bin, const fs::path& work) {
  fs::create_directories(work);
  const fs::path log = work.parent_path() / "log.txt";
  const std::string texgen = quoted((bin / "texgen").string());
  const std::string in_work = "cd " + quoted(work.string()) + " && ";
  ASSERT_EQ(shell(in_work + texgen + " -q solid --preset marble-green --size 32 -o green", log), 0)
      << read_text(log);
  EXPECT_TRUE(fs::exists(work / "green/marble.json"));
  ASSERT_EQ(shell(in_work + texgen + " rd --list", log), 0) << read_text(log);
  EXPECT_NE(read_text(log).find("spots-turk"), std::string::npos) << read_text(log);
  ASSERT_EQ(shell(in_work + texgen +
                      " -q solid granite --size 48 --tiles 2 --emit-jobs jobs.jsonl -o tiled && " +
                      texgen + " -q batch jobs.jsonl && " + texgen +
                      " -q stitch tiled/tiles -o tiled && " + texgen +
                      " -q solid granite --size 48 -o whole",
                  log),
            0)
      << read_text(log);
  for (const std::string& suffix : testing::map_suffixes()) {
    EXPECT_TRUE(read_text(work / "tiled" / ("granite" + suffix)) ==
                read_text(work / "whole" / ("granite" + suffix)))
        << suffix;
  }
}

TEST(CliInstall, AnInstalledMovedPrefixFindsItsPresetsWithTheSourceTreeOutOfReach) {
  testing::Sandbox sandbox;
  const fs::path prefix = sandbox.work() / "prefix";
  const fs::path log = sandbox.work() / "install.txt";
  ASSERT_EQ(shell("cmake --install " + quoted(build_tree().string()) + " --prefix " +
                      quoted(prefix.string()) + " --strip",
                  log),
            0)
      << read_text(log);
  EXPECT_TRUE(fs::is_regular_file(prefix / "bin/texgen"));
  EXPECT_TRUE(fs::is_regular_file(prefix / "share/texgen/presets/solid/marble-green.json"));
  EXPECT_TRUE(
      fs::is_regular_file(prefix / "share/texgen/presets/reaction-diffusion/spots-turk.json"));
  // Nothing in the installed binary names the source tree (presets used to be found there).
  EXPECT_EQ(read_text(prefix / "bin/texgen").find(TEXGEN_SOURCE_DIR), std::string::npos);
  const fs::path moved = sandbox.work() / "elsewhere" / "opt";
  fs::create_directories(moved.parent_path());
  fs::rename(prefix, moved);
  expect_installed_texgen_works(moved / "bin", sandbox.work() / "run");
}

TEST(CliInstall, TheDebPackageDependsOnInstalledDebianRuntimePackagesAndRunsUnpacked) {
  testing::Sandbox sandbox;
  const fs::path log = sandbox.work() / "cpack.txt";
  ASSERT_EQ(shell("cd " + quoted(build_tree().string()) + " && cpack -G DEB -B " +
                      quoted((sandbox.work() / "package").string()),
                  log),
            0)
      << read_text(log);
  fs::path deb;
  for (const auto& entry : fs::directory_iterator(sandbox.work() / "package")) {
    if (entry.path().extension() == ".deb") deb = entry.path();
  }
  ASSERT_FALSE(deb.empty()) << read_text(log);
  EXPECT_EQ(deb.filename().string().rfind("texgen_", 0), 0u) << deb;
  const fs::path depends = sandbox.work() / "depends.txt";
  ASSERT_EQ(shell("dpkg-deb -f " + quoted(deb.string()) + " Depends", depends), 0);
  const std::string list = read_text(depends);
  for (const char* package : {"libopenimageio2.4", "libopenmesh1", "libembree3-3", "libtbb12"}) {
    EXPECT_NE(list.find(package), std::string::npos) << list;
  }
  // Every dependency is a Debian package this (Debian 12) machine has installed.
  const std::string check =
      "dpkg-deb -f " + quoted(deb.string()) +
      " Depends | tr ',' '\\n' | sed 's/(.*//; s/ //g' | grep . | while read p; do "
      "dpkg-query -W -f='${Status}\\n' \"$p\" | grep -q 'install ok installed' || "
      "{ echo missing $p; exit 1; }; done";
  EXPECT_EQ(shell(check, log), 0) << read_text(log);
  const fs::path root = sandbox.work() / "root";
  ASSERT_EQ(shell("dpkg-deb -x " + quoted(deb.string()) + " " + quoted(root.string()), log), 0)
      << read_text(log);
  expect_installed_texgen_works(root / "usr/bin", sandbox.work() / "run");
}

}  // namespace
}  // namespace texgen::cli
