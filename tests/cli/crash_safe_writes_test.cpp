// Crash-safe writes (issue 14 §2): `texgen` SIGKILLed at random moments leaves its output
// folder as it was or complete and valid; the next run removes what the killed one left; a
// write that fails (file size limit, read-only folder) gives one line and leaves nothing.

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "cli_test_support.hpp"
#include "texgen/core/staged_files.hpp"

namespace texgen::cli {
namespace {

namespace fs = std::filesystem;
using testing::quoted;
using testing::read_json;
using testing::RunResult;
using testing::Sandbox;

/// The visible files of `dir` (not the hidden .texgen-* folders) with their size and mtime.
using Snapshot = std::map<std::string, std::pair<std::uintmax_t, std::int64_t>>;

bool is_texgen_leftover(const std::string& name) {
  return name.rfind(".texgen-", 0) == 0;
}

Snapshot snapshot(const fs::path& dir) {
  Snapshot files;
  std::error_code error;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (is_texgen_leftover(name)) continue;
    struct stat info {};
    ::stat(it->path().c_str(), &info);
    files[name] = {
        static_cast<std::uintmax_t>(info.st_size),
        static_cast<std::int64_t>(info.st_mtim.tv_sec) * 1000000000 + info.st_mtim.tv_nsec};
  }
  return files;
}

std::vector<std::string> leftovers(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code error;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    if (is_texgen_leftover(it->path().filename().string())) {
      names.push_back(it->path().filename().string());
    }
  }
  return names;
}

/// `path` opens with OIIO as an image of width x height; decodes it whole.
void expect_image(const fs::path& path, int width, int height) {
  ASSERT_TRUE(fs::exists(path)) << path;
  const testing::DecodedImage image = testing::decode(path);
  EXPECT_EQ(image.spec.width, width) << path;
  EXPECT_EQ(image.spec.height, height) << path;
}

/// Every file the manifest `<dir>/<name>.json` names is present and decodes at size^2.
void expect_complete_set(const fs::path& dir, const std::string& name, int size) {
  const fs::path manifest_path = dir / (name + ".json");
  ASSERT_TRUE(fs::exists(manifest_path)) << manifest_path;
  const nlohmann::json manifest = read_json(manifest_path);
  for (const auto& [kind, file] : manifest.at("files").items()) {
    expect_image(dir / file.get<std::string>(), size, size);
  }
  if (manifest.contains("mesh_file")) {
    const fs::path mesh = dir / manifest["mesh_file"].get<std::string>();
    EXPECT_GT(fs::file_size(mesh), 0u) << mesh;
  }
}

/// Starts `texgen <arguments>` (no shell: the kill reaches texgen itself) in `folder`.
pid_t spawn(const fs::path& folder, const std::vector<std::string>& arguments) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(folder.c_str()) != 0) ::_exit(127);
    std::vector<char*> argv{const_cast<char*>(TEXGEN_EXE)};
    for (const std::string& argument : arguments)
      argv.push_back(const_cast<char*>(argument.c_str()));
    argv.push_back(nullptr);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execv(TEXGEN_EXE, argv.data());
    ::_exit(127);
  }
  return pid;
}

/// Runs to the end; returns the seconds it took (for spreading the kill times).
double run_to_end(const fs::path& folder, const std::vector<std::string>& arguments) {
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  ::waitpid(spawn(folder, arguments), &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "texgen " << arguments.front();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// SIGKILLs a run after `seconds` (or lets it finish first); returns true when it was killed.
bool run_and_kill(const fs::path& folder, const std::vector<std::string>& arguments,
                  double seconds) {
  const pid_t pid = spawn(folder, arguments);
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  const bool killed = ::kill(pid, SIGKILL) == 0;
  int status = 0;
  ::waitpid(pid, &status, 0);
  return killed && WIFSIGNALED(status);
}

/// `runs` kills of `arguments` into `out`, at delays drawn from [0, 1.1 x its duration] with a
/// fixed seed. After each: the visible folder is as before the run, or `complete(out)` holds
/// (a run killed inside its commit leaves a journal: the next run's recovery completes it).
/// At the end a full run leaves no .texgen-* folder and a complete output.
template <typename Complete>
void kill_at_random_points(const fs::path& out, const std::vector<std::string>& arguments, int runs,
                           unsigned seed, Complete complete) {
  fs::create_directories(out);
  const double duration = run_to_end(out.parent_path(), arguments);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> delay(0.0, 1.1 * duration);
  int killed = 0;
  for (int run = 0; run < runs; ++run) {
    // Half the runs start from an empty folder, half replace a complete earlier output.
    if (run % 2 == 0) {
      fs::remove_all(out);
      fs::create_directories(out);
    }
    const Snapshot before = snapshot(out);
    const double seconds = delay(random);
    killed += run_and_kill(out.parent_path(), arguments, seconds) ? 1 : 0;
    SCOPED_TRACE("run " + std::to_string(run) + ", killed after " + std::to_string(seconds) + " s");
    bool journal = false;
    for (const std::string& name : leftovers(out)) {
      journal = journal || name.rfind(core::kCommitPrefix, 0) == 0;
    }
    if (journal) {
      core::recover_output_folder(out);  // what the next run into the folder does first
      complete(out);
    } else if (snapshot(out) != before) {
      complete(out);
    }
  }
  EXPECT_GE(killed, runs / 2) << "most runs must be killed before they end";
  run_to_end(out.parent_path(), arguments);
  EXPECT_TRUE(leftovers(out).empty()) << "the next run removes what killed runs left";
  complete(out);
}

TEST(CliCrashSafeWrites, SolidKilledAtRandomPointsLeavesItsFolderAsItWasOrComplete) {
  Sandbox sandbox;
  const fs::path out = sandbox.work() / "out";
  // 4096^2 takes tens of seconds a run on a loaded 2-core machine: 3 kills at the size the
  // issue names, 17 more at 1024^2 through the same phases (bake, encode, stage, commit).
  kill_at_random_points(out, {"solid", "marble", "--size", "4096", "-q", "-o", "out"}, 3, 14,
                        [](const fs::path& dir) { expect_complete_set(dir, "marble", 4096); });
  kill_at_random_points(out, {"solid", "marble", "--size", "1024", "-q", "-o", "out"}, 17, 15,
                        [](const fs::path& dir) { expect_complete_set(dir, "marble", 1024); });
}

TEST(CliCrashSafeWrites, MeshKilledAtRandomPointsLeavesItsFolderAsItWasOrComplete) {
  Sandbox sandbox;
  kill_at_random_points(sandbox.work() / "out", {"mesh", "--size", "512", "-q", "-o", "out"}, 20,
                        16, [](const fs::path& dir) {
                          expect_complete_set(dir, "torus", 512);
                          EXPECT_TRUE(fs::exists(dir / "torus.mtl"));
                        });
}

TEST(CliCrashSafeWrites, TurntableKilledAtRandomPointsLeavesItsFolderAsItWasOrComplete) {
  Sandbox sandbox;
  ASSERT_EQ(sandbox.run("solid marble --size 128 -q -o set").exit_code, 0);
  constexpr int kFrames = 12;
  kill_at_random_points(sandbox.work() / "out",
                        {"preview", "set", "--turntable", std::to_string(kFrames), "--size",
                         "160x120", "-q", "-o", "out/t.png"},
                        20, 17, [](const fs::path& dir) {
                          EXPECT_EQ(snapshot(dir).size(), static_cast<std::size_t>(kFrames));
                          for (int frame = 0; frame < kFrames; ++frame) {
                            char name[32];
                            std::snprintf(name, sizeof name, "t_%04d.png", frame);
                            expect_image(dir / name, 160, 120);
                          }
                        });
}

TEST(CliCrashSafeWrites, NextRunRemovesOnlyWhatKilledRunsLeft) {
  Sandbox sandbox;
  const fs::path out = sandbox.work() / "out";
  fs::create_directories(out);
  // A dead process's pid: a child that has exited and been reaped.
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const std::string stage = core::kStagePrefix + std::to_string(dead) + "-0";
  fs::create_directories(out / stage / "parts");
  sandbox.write_file("out/" + stage + "/parts/marble_basecolor.png", "half");
  // A live run's folder (this test's pid) and files merely resembling leftovers stay.
  const std::string live = core::kStagePrefix + std::to_string(::getpid()) + "-0";
  fs::create_directories(out / live);
  sandbox.write_file("out/.texgen-stage-notes", "mine");
  sandbox.write_file("out/.marble_basecolor.png.tmp-1-2", "mine");
  sandbox.write_file("out/keep.txt", "mine");
  ASSERT_EQ(sandbox.run("solid marble --size 16 -q -o out").exit_code, 0);
  EXPECT_FALSE(fs::exists(out / stage));
  EXPECT_TRUE(fs::exists(out / live));
  for (const char* mine : {".texgen-stage-notes", ".marble_basecolor.png.tmp-1-2", "keep.txt"}) {
    EXPECT_EQ(testing::read_text(out / mine), "mine") << mine;
  }
  expect_complete_set(out, "marble", 16);
}

/// Runs `command` (already quoted) through bash in work(), capturing stderr.
RunResult run_shell(const Sandbox& sandbox, const std::string& command) {
  const fs::path err = sandbox.work().parent_path() / "shell_stderr.txt";
  const std::string line = "cd " + quoted(sandbox.work().string()) + " && bash -c " +
                           quoted(command) + " >/dev/null 2>" + quoted(err.string());
  const int status = std::system(line.c_str());
  RunResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.err = testing::read_text(err);
  return result;
}

void expect_one_line_failure(const RunResult& result, const std::string& command) {
  EXPECT_NE(result.exit_code, 0) << command;
  ASSERT_EQ(result.error_lines().size(), 1u) << command << "\n" << result.err;
  EXPECT_EQ(result.err.rfind("texgen: ", 0), 0u) << result.err;
}

TEST(CliCrashSafeWrites, WritesPastAFileSizeLimitFailInOneLineLeavingNothing) {
  Sandbox sandbox;
  ASSERT_EQ(sandbox.run("solid marble --size 64 -q -o set").exit_code, 0);
  ASSERT_EQ(sandbox.run("solid marble --size 64 -q -o old").exit_code, 0);
  const std::string exe = quoted(TEXGEN_EXE);
  // ulimit -f counts 1024-byte blocks: 64 KiB holds none of these outputs whole.
  for (const std::string command :
       {"solid marble --size 1024 -q -o fresh", "solid marble --size 1024 -q -o old",
        "mesh --size 1024 -q -o fresh", "preview set --size 1024 -q -o fresh/p.exr",
        "preview set --size 256 --turntable 20 -q -o old/t.exr"}) {
    const Snapshot before = snapshot(sandbox.work() / "old");
    const RunResult result = run_shell(sandbox, "ulimit -f 64; exec " + exe + " " + command);
    expect_one_line_failure(result, command);
    EXPECT_FALSE(fs::exists(sandbox.work() / "fresh")) << command << ": something was left";
    EXPECT_EQ(snapshot(sandbox.work() / "old"), before) << command;
    EXPECT_TRUE(leftovers(sandbox.work() / "old").empty()) << command;
  }
}

TEST(CliCrashSafeWrites, ReadOnlyFolderFailsInOneLineLeavingItAsItWas) {
  Sandbox sandbox;
  ASSERT_EQ(sandbox.run("solid marble --size 32 -q -o ro").exit_code, 0);
  const fs::path ro = sandbox.work() / "ro";
  // Root writes through mode bits: run texgen as nobody then (setpriv, util-linux).
  std::string prefix;
  if (::geteuid() == 0) {
    if (std::system("setpriv --reuid=65534 --regid=65534 --clear-groups true") != 0) {
      GTEST_SKIP() << "running as root without setpriv: a read-only mode does not stop root";
    }
    prefix = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
  }
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                          fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  const Snapshot before = snapshot(ro);
  const std::string exe = quoted(TEXGEN_EXE);
  for (const std::string command : {"solid marble --size 32 -q -o ro", "mesh --size 32 -q -o ro",
                                    "preview ro --size 32 -q -o ro/p.png"}) {
    const RunResult result = run_shell(sandbox, prefix + exe + " " + command);
    expect_one_line_failure(result, command);
    EXPECT_EQ(snapshot(ro), before) << command;
    EXPECT_TRUE(leftovers(ro).empty()) << command;
  }
  fs::permissions(ro, fs::perms::owner_all, fs::perm_options::add);
}

}  // namespace
}  // namespace texgen::cli
