// `texgen mesh info`: the report of a mesh the test writes, its JSON form, and the error
// contract for files that are missing, of an unknown kind or malformed.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test_support.hpp"

namespace texgen::cli {
namespace {

using testing::Sandbox;

/// A closed tetrahedron as OFF.
const char* kTetrahedron =
    "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

TEST(CliMeshInfo, JsonReportsCountsOfAClosedTetrahedron) {
  Sandbox sandbox;
  sandbox.write_file("tet.off", kTetrahedron);
  const testing::RunResult result = sandbox.run("mesh info tet.off --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json info = nlohmann::json::parse(result.out);
  EXPECT_EQ(info.at("vertices"), 4);
  EXPECT_EQ(info.at("boundary_loops"), 0);
  EXPECT_EQ(info.at("closed"), true);
  EXPECT_EQ(info.at("components"), 1);
}

TEST(CliMeshInfo, TextReportNamesGenusAndBoundary) {
  Sandbox sandbox;
  sandbox.write_file("tet.off", kTetrahedron);
  const testing::RunResult result = sandbox.run("mesh info tet.off");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("genus"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("closed"), std::string::npos) << result.out;
}

TEST(CliMeshInfo, BadFilesGiveOneLineNamingTheFile) {
  Sandbox sandbox;
  sandbox.write_file("broken.off", "OFF\n4 4 0\n0 0 0\n1 0\n");
  sandbox.write_file("mesh.xyz", "not a mesh\n");
  for (const char* file : {"missing.obj", "mesh.xyz", "broken.off"}) {
    const testing::RunResult result = sandbox.run(std::string("mesh info ") + file);
    EXPECT_NE(result.exit_code, 0) << file;
    const std::vector<std::string> lines = result.error_lines();
    ASSERT_EQ(lines.size(), 1u) << file << "\nstderr:\n" << result.err;
    EXPECT_EQ(lines.front().rfind("texgen: ", 0), 0u) << lines.front();
    EXPECT_NE(lines.front().find(file), std::string::npos) << lines.front();
  }
}

}  // namespace
}  // namespace texgen::cli
