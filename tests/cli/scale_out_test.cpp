// `texgen batch`, `texgen solid --tiles N --emit-jobs F` and `texgen stitch`: many jobs in one
// process, tile jobs run by texgen or GNU parallel, and the stitched set equal to the whole.

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli_test_support.hpp"

namespace texgen::cli {
namespace {

using testing::expect_refused;
using testing::map_suffixes;
using testing::quoted;
using testing::read_text;
using testing::Sandbox;

/// The JSON result lines a batch printed.
std::vector<nlohmann::json> result_lines(const std::string& out) {
  std::vector<nlohmann::json> lines;
  std::istringstream stream(out);
  for (std::string line; std::getline(stream, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

/// Every map of set `name` in `a` equals the one in `b` byte for byte.
void expect_same_maps(const std::filesystem::path& a, const std::filesystem::path& b,
                      const std::string& name) {
  for (const std::string& suffix : map_suffixes()) {
    const std::string file = name + suffix;
    ASSERT_TRUE(std::filesystem::exists(a / file)) << a / file;
    ASSERT_TRUE(std::filesystem::exists(b / file)) << b / file;
    EXPECT_TRUE(read_text(a / file) == read_text(b / file)) << file << " differs";
  }
}

TEST(CliBatch, RunsEveryJobPrintsOneResultLineEachAndFailsWhenOneFailed) {
  Sandbox sandbox;
  sandbox.write_file("jobs.jsonl",
                     "[\"solid\", \"marble\", \"--size\", \"32\", \"-o\", \"a\"]\n"
                     "\n"
                     "[\"solid\", \"no-such-pattern\", \"-o\", \"b\"]\n"
                     "[\"solid\", \"wood\", \"--size\", \"32\", \"-o\", \"c\"]\n");
  const testing::RunResult result = sandbox.run("batch jobs.jsonl");
  EXPECT_NE(result.exit_code, 0) << "one job failed";
  const std::vector<nlohmann::json> lines = result_lines(result.out);
  ASSERT_EQ(lines.size(), 3u) << result.out;
  EXPECT_TRUE(lines[0]["ok"].get<bool>());
  EXPECT_EQ(lines[0]["line"], 1);
  EXPECT_FALSE(lines[1]["ok"].get<bool>());
  EXPECT_EQ(lines[1]["line"], 3);
  EXPECT_NE(lines[1]["error"].get<std::string>().find("no-such-pattern"), std::string::npos);
  EXPECT_TRUE(lines[2]["ok"].get<bool>()) << "a failed job does not stop the rest";
  EXPECT_TRUE(std::filesystem::exists(sandbox.work() / "a/marble.json"));
  EXPECT_TRUE(std::filesystem::exists(sandbox.work() / "c/wood.json"));
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "b"));
  EXPECT_NE(result.err.find("1 of 3 job(s) failed"), std::string::npos) << result.err;
}

TEST(CliBatch, ReadsStandardInputAndSucceedsWhenEveryJobDoes) {
  Sandbox sandbox;
  sandbox.write_file("jobs.jsonl", "[\"solid\", \"cells\", \"--size\", \"16\", \"-o\", \"x\"]\n");
  const testing::RunResult result = sandbox.run("batch - < jobs.jsonl");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  ASSERT_EQ(result_lines(result.out).size(), 1u) << "the job's own 'wrote' line goes to stderr";
  EXPECT_TRUE(std::filesystem::exists(sandbox.work() / "x/cells.json"));
}

TEST(CliBatch, AnEmptyOutputIsTheJobsOwnErrorNotACrashOfTheBatch) {
  // fuzzer finding: `-o ""` made the clash check's std::filesystem::absolute throw.
  Sandbox sandbox;
  sandbox.write_file("jobs.jsonl",
                     "[\"stitch\", \"t\", \"-o\", \"\"]\n"
                     "[\"solid\", \"wood\", \"--size\", \"16\", \"-o\", \"\"]\n");
  const testing::RunResult result = sandbox.run("batch jobs.jsonl");
  EXPECT_NE(result.exit_code, 0);
  const std::vector<nlohmann::json> lines = result_lines(result.out);
  ASSERT_EQ(lines.size(), 2u) << result.out << result.err;
  for (const nlohmann::json& line : lines) {
    EXPECT_FALSE(line["ok"].get<bool>());
    EXPECT_NE(line["error"].get<std::string>().find("no output folder"), std::string::npos) << line;
  }
}

TEST(CliBatch, FailFastStopsAtTheFirstFailure) {
  Sandbox sandbox;
  sandbox.write_file("jobs.jsonl",
                     "[\"solid\", \"no-such-pattern\", \"-o\", \"b\"]\n"
                     "[\"solid\", \"wood\", \"--size\", \"16\", \"-o\", \"c\"]\n");
  const testing::RunResult result = sandbox.run("batch --fail-fast jobs.jsonl");
  EXPECT_NE(result.exit_code, 0);
  EXPECT_EQ(result_lines(result.out).size(), 1u);
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "c"));
}

TEST(CliBatch, BadJobLinesAreRefusedInOneLineEachAndNothingRunsUnderFailFast) {
  Sandbox sandbox;
  for (const auto& [line, expected] : std::vector<std::pair<std::string, std::string>>{
           {"{not json", "is not JSON"},
           // fuzzer finding: a number too large for a double made nlohmann throw
           // out_of_range, not parse_error, and the batch died with "terminate called"
           {"-1e400", "is not JSON"},
           {"[\"bogus\", \"x\"]", "not a subcommand"},
           {"[\"batch\", \"more.jsonl\"]", "a job is one subcommand"},
           {"[1, 2]", "not a non-empty JSON array of strings"},
           {"[\"solid\", \"wood\", \"-o\", \"same\"]", "give each job its own output"}}) {
    sandbox.write_file(
        "jobs.jsonl",
        "[\"solid\", \"wood\", \"--size\", \"16\", \"-o\", \"same\"]\n" + line + "\n");
    const std::string error = expect_refused(sandbox, "batch --fail-fast jobs.jsonl");
    EXPECT_NE(error.find(expected), std::string::npos) << line << " -> " << error;
    EXPECT_NE(error.find("job line 2"), std::string::npos) << error;
  }
  expect_refused(sandbox, "batch missing.jsonl");
}

TEST(CliTiles, EmittedJobsRunByBatchStitchToTheWholeImageByteForByte) {
  Sandbox sandbox;
  // 301 px in 4x4 tiles: uneven edges (76, 76, 76, 73).
  const std::string image = "solid granite --size 301 --seed 5 --set octaves=5";
  ASSERT_EQ(sandbox.run("-q " + image + " -o whole").exit_code, 0);
  const testing::RunResult emitted = sandbox.run("--threads 1 --max-memory 4G " + image +
                                                 " --tiles 4 --emit-jobs jobs.jsonl -o tiled");
  ASSERT_EQ(emitted.exit_code, 0) << emitted.err;
  EXPECT_FALSE(std::filesystem::exists(sandbox.work() / "tiled")) << "emitting renders nothing";
  const std::string jobs = read_text(sandbox.work() / "jobs.jsonl");
  EXPECT_EQ(std::count(jobs.begin(), jobs.end(), '\n'), 16);
  EXPECT_NE(jobs.find("\"--region\",\"228,228,73,73\""), std::string::npos) << jobs;
  // The global flags (and their values) before the subcommand are the emitting run's own.
  EXPECT_EQ(jobs.find("--threads"), std::string::npos) << jobs;
  EXPECT_EQ(jobs.find("4G"), std::string::npos) << jobs;
  const testing::RunResult batch = sandbox.run("-q batch jobs.jsonl");
  ASSERT_EQ(batch.exit_code, 0) << batch.err;
  const testing::RunResult stitch = sandbox.run("-q stitch tiled/tiles -o tiled");
  ASSERT_EQ(stitch.exit_code, 0) << stitch.err;
  expect_same_maps(sandbox.work() / "whole", sandbox.work() / "tiled", "granite");
  const nlohmann::json manifest = testing::read_json(sandbox.work() / "tiled/granite.json");
  EXPECT_EQ(manifest["stitched_from"]["tiles"], 16);
  EXPECT_EQ(manifest["region"]["width"], 301);
  EXPECT_EQ(manifest["seed"], 5);
}

TEST(CliTiles, GnuParallelRunsTheJobsAndTheStitchEqualsTheWholeImage) {
  ASSERT_EQ(std::system("command -v parallel >/dev/null 2>&1"), 0)
      << "GNU parallel is missing (scripts/setup.sh installs it)";
  Sandbox sandbox;
  const std::string image = "solid marble --size 128 --tileable";
  ASSERT_EQ(sandbox.run("-q " + image + " -o whole").exit_code, 0);
  ASSERT_EQ(sandbox.run("-q " + image + " --tiles 2 --emit-jobs jobs.jsonl -o tiled").exit_code, 0);
  const std::string command = "cd " + quoted(sandbox.work().string()) +
                              " && parallel --will-cite --pipe -N1 -j2 " + quoted(TEXGEN_EXE) +
                              " -q batch - < jobs.jsonl > results.jsonl 2> parallel.err";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_text(sandbox.work() / "parallel.err");
  EXPECT_EQ(result_lines(read_text(sandbox.work() / "results.jsonl")).size(), 4u);
  ASSERT_EQ(sandbox.run("-q stitch tiled/tiles -o tiled").exit_code, 0);
  expect_same_maps(sandbox.work() / "whole", sandbox.work() / "tiled", "marble");
}

TEST(CliTiles, BadTileRequestsAreRefusedInOneLine) {
  Sandbox sandbox;
  EXPECT_NE(expect_refused(sandbox, "solid wood --size 64 --tiles 2 -o t").find("--emit-jobs"),
            std::string::npos);
  EXPECT_NE(
      expect_refused(sandbox, "solid wood --size 64 --emit-jobs j.jsonl -o t").find("--tiles"),
      std::string::npos);
  EXPECT_NE(expect_refused(
                sandbox, "solid wood --size 64 --tiles 2 --region 0,0,8,8 --emit-jobs j.jsonl -o t")
                .find("drop --region"),
            std::string::npos);
  expect_refused(sandbox, "solid wood --size 64 --tiles 0 --emit-jobs j.jsonl -o t");
  // 5 tiles of ceil(6/5) = 2 px overrun a 6 px image.
  EXPECT_NE(expect_refused(sandbox, "solid wood --size 6 --tiles 5 --emit-jobs j.jsonl -o t")
                .find("empty tiles"),
            std::string::npos);
}

/// Writes 2x2 tiles of a 64 px wood image into tiles/ and returns the sandbox ready to stitch.
void write_tiles(const Sandbox& sandbox) {
  ASSERT_EQ(sandbox.run("-q solid wood --size 64 --tiles 2 --emit-jobs jobs.jsonl -o .").exit_code,
            0);
  ASSERT_EQ(sandbox.run("-q batch jobs.jsonl").exit_code, 0);
}

TEST(CliStitch, AMissingTileIsNamedByAnUncoveredPixel) {
  Sandbox sandbox;
  write_tiles(sandbox);
  std::filesystem::remove_all(sandbox.work() / "tiles/tile_r1_c0");
  EXPECT_NE(expect_refused(sandbox, "stitch tiles -o out").find("pixel 0,32 is in none"),
            std::string::npos);
}

TEST(CliStitch, ATileFromAnotherCommandIsRefusedByItsKey) {
  Sandbox sandbox;
  write_tiles(sandbox);
  std::filesystem::remove_all(sandbox.work() / "tiles/tile_r1_c1");
  ASSERT_EQ(sandbox.run("-q solid wood --size 64 --seed 9 --region 32,32,32,32 -o tiles/tile_r1_c1")
                .exit_code,
            0);
  EXPECT_NE(expect_refused(sandbox, "stitch tiles -o out").find("in \"seed\""), std::string::npos);
}

TEST(CliStitch, OverlappingTilesAreRefused) {
  Sandbox sandbox;
  write_tiles(sandbox);
  ASSERT_EQ(sandbox.run("-q solid wood --size 64 --region 16,16,8,8 -o tiles/extra").exit_code, 0);
  EXPECT_NE(expect_refused(sandbox, "stitch tiles -o out").find("overlaps"), std::string::npos);
}

TEST(CliStitch, AMissingMapFileIsNamed) {
  Sandbox sandbox;
  write_tiles(sandbox);
  std::filesystem::remove(sandbox.work() / "tiles/tile_r0_c1/wood_normal.png");
  EXPECT_NE(expect_refused(sandbox, "stitch tiles -o out").find("wood_normal.png"),
            std::string::npos);
}

TEST(CliStitch, AFolderWithoutTilesIsRefused) {
  Sandbox sandbox;
  std::filesystem::create_directories(sandbox.work() / "empty/sub");
  EXPECT_NE(expect_refused(sandbox, "stitch empty -o out").find("holds no tile sets"),
            std::string::npos);
  expect_refused(sandbox, "stitch nowhere -o out");
}

}  // namespace
}  // namespace texgen::cli
