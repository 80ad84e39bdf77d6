// `texgen --help`, `--version`, `texgen solid --help`, `texgen solid --list`.

#include <gtest/gtest.h>

#include "cli_test_support.hpp"

namespace texgen::cli {
namespace {

using testing::Sandbox;

TEST(CliHelp, TopLevelHelpExitsZeroAndNamesTheSubcommands) {
  Sandbox sandbox;
  const testing::RunResult result = sandbox.run("--help");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("solid"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("--threads"), std::string::npos) << result.out;
  EXPECT_EQ(result.err, "");
}

TEST(CliHelp, VersionExitsZeroAndPrintsTheProgramAndVersion) {
  Sandbox sandbox;
  const testing::RunResult result = sandbox.run("--version");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_EQ(result.out.rfind("texgen ", 0), 0u) << result.out;
  EXPECT_GT(result.out.size(), std::string("texgen \n").size());
}

TEST(CliHelp, SolidHelpListsEveryPatternAndPointsToTheParameterHelp) {
  Sandbox sandbox;
  const testing::RunResult result = sandbox.run("solid --help");
  EXPECT_EQ(result.exit_code, 0);
  for (const char* pattern : {"marble", "granite", "wood", "cells", "clouds"}) {
    EXPECT_NE(result.out.find("\n  " + std::string(pattern) + " "), std::string::npos)
        << pattern << " missing from\n"
        << result.out;
  }
  EXPECT_NE(result.out.find("texgen solid --list"), std::string::npos);
  EXPECT_NE(result.out.find("texgen solid <pattern> --help"), std::string::npos);
  EXPECT_NE(result.out.find("--region"), std::string::npos);
}

TEST(CliHelp, ListPrintsEveryPatternsParameters) {
  Sandbox sandbox;
  const testing::RunResult result = sandbox.run("solid --list");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  for (const char* pattern : {"marble: ", "granite: ", "wood: ", "cells: ", "clouds: "}) {
    EXPECT_NE(result.out.find(pattern), std::string::npos) << pattern;
  }
  EXPECT_NE(result.out.find("default "), std::string::npos);
  EXPECT_TRUE(sandbox.entries().empty());
}

TEST(CliHelp, PatternHelpShowsThatPatternsParametersAsListed) {
  Sandbox sandbox;
  const testing::RunResult list = sandbox.run("solid marble --list");
  ASSERT_EQ(list.exit_code, 0) << list.err;
  EXPECT_EQ(list.out.rfind("marble: ", 0), 0u) << list.out;
  EXPECT_EQ(list.out.find("granite: "), std::string::npos) << "only marble's parameters";
  const testing::RunResult help = sandbox.run("solid marble --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find(list.out), std::string::npos) << help.out;
}

}  // namespace
}  // namespace texgen::cli
