// StagedFiles' protocol: files stay hidden until the commit, land together, and what a killed
// run leaves (a stage folder, a commit journal) is deleted or finished by the next writer.

#include "texgen/core/staged_files.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "test_support.hpp"
#include "texgen/core/error.hpp"

namespace texgen::core {
namespace {

namespace fs = std::filesystem;
using testing::TemporaryFolder;

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::string read(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

/// The pid of a process that has exited and been reaped.
pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

TEST(StagedFiles, NothingIsVisibleBeforeTheCommitAndEverythingAfterIt) {
  TemporaryFolder folder;
  write(folder.path() / "set.json", "old manifest");
  {
    StagedFiles staged(folder.path());
    write(staged.stage("set_map.png"), "new map");
    write(staged.stage("set.json", StagedRole::marker), "new manifest");
    EXPECT_FALSE(fs::exists(folder.path() / "set_map.png"));
    EXPECT_EQ(read(folder.path() / "set.json"), "old manifest");
    staged.commit();
  }
  EXPECT_EQ(read(folder.path() / "set_map.png"), "new map");
  EXPECT_EQ(read(folder.path() / "set.json"), "new manifest");
  EXPECT_EQ(folder.entries(), (std::vector<std::string>{"set.json", "set_map.png"}));
}

TEST(StagedFiles, AnAbandonedStageLeavesTheFolderAsItWas) {
  TemporaryFolder folder;
  write(folder.path() / "keep.txt", "mine");
  {
    StagedFiles staged(folder.path());
    write(staged.stage("a.png"), "a");
  }
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"keep.txt"});
}

TEST(StagedFiles, NamesThatAreNotPlainOrStagedTwiceAreRefused) {
  TemporaryFolder folder;
  StagedFiles staged(folder.path());
  EXPECT_THROW(staged.stage("sub/a.png"), Error);
  EXPECT_THROW(staged.stage(".."), Error);
  staged.stage("a.png");
  EXPECT_THROW(staged.stage("a.png"), Error);
}

TEST(StagedFiles, RecoveryDeletesADeadRunsStageFolder) {
  TemporaryFolder folder;
  const fs::path stage = folder.path() / (kStagePrefix + std::to_string(dead_pid()) + "-3");
  write(stage / "parts" / "a.png", "half written");
  write(folder.path() / "a.png", "old");
  recover_output_folder(folder.path());
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"a.png"});
  EXPECT_EQ(read(folder.path() / "a.png"), "old");
}

TEST(StagedFiles, RecoveryFinishesADeadRunsCommitMarkersLast) {
  TemporaryFolder folder;
  // Killed inside its commit: b.png already landed, a.png and the manifest had not.
  const fs::path journal = folder.path() / (kCommitPrefix + std::to_string(dead_pid()) + "-0");
  write(journal / "parts" / "a.png", "new a");
  write(journal / "markers" / "set.json", "new manifest");
  fs::create_directories(journal / "parts");
  write(folder.path() / "a.png", "old a");
  write(folder.path() / "b.png", "new b");
  recover_output_folder(folder.path());
  EXPECT_EQ(folder.entries(), (std::vector<std::string>{"a.png", "b.png", "set.json"}));
  EXPECT_EQ(read(folder.path() / "a.png"), "new a");
  EXPECT_EQ(read(folder.path() / "set.json"), "new manifest");
}

TEST(StagedFiles, RecoveryLeavesLiveRunsAndLookalikesAlone) {
  TemporaryFolder folder;
  const std::string live = kStagePrefix + std::to_string(::getpid()) + "-7";
  write(folder.path() / live / "parts" / "a.png", "being written");
  const std::string dead = std::to_string(dead_pid());
  for (const std::string& name : {std::string(".texgen-stage-notes"), "texgen-stage-" + dead + "-1",
                                  std::string(".texgen-stage-x-1")}) {
    write(folder.path() / name, "mine");
  }
  const std::vector<std::string> before = folder.entries();
  recover_output_folder(folder.path());
  EXPECT_EQ(folder.entries(), before);
  recover_output_folder(folder.path() / "missing");  // no folder: nothing to do, no throw
}

}  // namespace
}  // namespace texgen::core
