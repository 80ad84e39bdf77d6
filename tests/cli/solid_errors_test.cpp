// Every bad input of `texgen solid`: one line `texgen: ...` on stderr, a non-zero exit, and
// nothing written.

#include <gtest/gtest.h>

#include "cli_test_support.hpp"

namespace texgen::cli {
namespace {

using testing::expect_refused;
using testing::Sandbox;

TEST(CliSolidErrors, SizesOutsideOneTo32768AreRefused) {
  Sandbox sandbox;
  for (const char* size : {"0", "-3", "32769", "100000000000", "abc", "1.5"}) {
    expect_refused(sandbox, std::string("solid marble -o out --size ") + size);
  }
}

TEST(CliSolidErrors, RegionsOutsideTheImageOrMalformedAreRefused) {
  Sandbox sandbox;
  for (const char* region : {"60,0,10,10", "0,0,65,1", "-1,0,4,4", "0,0,0,4", "1,2,3", "1,2,3,4,5",
                             "a,b,c,d", "1,,2,3"}) {
    const std::string line =
        expect_refused(sandbox, std::string("solid marble --size 64 -o out --region ") + region);
    EXPECT_NE(line.find("--region"), std::string::npos) << line;
  }
}

TEST(CliSolidErrors, CompressionsOutsideTheirRangeAreRefusedNamingTheOption) {
  Sandbox sandbox;
  for (const char* level : {"10", "-1", "abc", "1.5"}) {
    const std::string line = expect_refused(
        sandbox, std::string("solid marble --size 8 -o out --png-compression ") + level);
    EXPECT_NE(line.find("--png-compression"), std::string::npos) << line;
  }
  for (const char* name : {"dwaa", "b44", "ZIP", ""}) {
    const std::string line = expect_refused(
        sandbox, std::string("solid marble --size 8 -o out --exr-compression '") + name + "'");
    EXPECT_NE(line.find("--exr-compression"), std::string::npos) << line;
  }
}

TEST(CliSolidErrors, NonPositiveExtentIsRefused) {
  Sandbox sandbox;
  expect_refused(sandbox, "solid marble --size 8 -o out --extent 0");
  expect_refused(sandbox, "solid marble --size 8 -o out --extent -2");
  expect_refused(sandbox, "solid marble --size 8 -o out --tile-period 0");
}

TEST(CliSolidErrors, SeedsOutsideTheUnsigned64BitRangeAreRefused) {
  Sandbox sandbox;
  for (const char* seed : {"-1", "18446744073709551616", "0x10", "seven"}) {
    const std::string line =
        expect_refused(sandbox, std::string("solid marble --size 8 -o out --seed ") + seed);
    EXPECT_NE(line.find("--seed"), std::string::npos) << line;
  }
}

TEST(CliSolidErrors, UnknownPatternIsRefusedListingTheValidOnes) {
  Sandbox sandbox;
  const std::string line = expect_refused(sandbox, "solid marbel --size 8 -o out");
  EXPECT_NE(line.find("marbel"), std::string::npos) << line;
  EXPECT_NE(line.find("marble"), std::string::npos) << line;
  EXPECT_NE(line.find("granite"), std::string::npos) << line;
  expect_refused(sandbox, "solid marbel --list");
}

TEST(CliSolidErrors, UnknownParameterIsRefusedListingTheValidOnes) {
  Sandbox sandbox;
  const std::string line = expect_refused(sandbox, "solid marble --size 8 -o out --set veinz=3");
  EXPECT_NE(line.find("veinz"), std::string::npos) << line;
  EXPECT_NE(line.find("amplitude"), std::string::npos) << "valid keys listed: " << line;
}

TEST(CliSolidErrors, MalformedAssignmentsAreRefused) {
  Sandbox sandbox;
  for (const char* assignment : {"amplitude", "=3", "amplitude="}) {
    expect_refused(sandbox, std::string("solid marble --size 8 -o out --set ") + assignment);
  }
}

// set_fuzz finding: a value that is not JSON is kept as a string, and a string that is not
// UTF-8 made nlohmann::json throw type_error (not a core::Error) when the colour-ramp
// reader quoted it in its refusal.
TEST(CliSolidErrors, AssignmentsThatAreNotUtf8AreRefusedNamingTheOption) {
  Sandbox sandbox;
  for (const char* assignment :
       {"color_ramp=[{\"t\":1,\"colo\x8e\xe1:[1]}]", "mode=\xff", "\xc3=1"}) {
    const std::string line = expect_refused(
        sandbox, std::string("solid marble --size 8 -o out --set '") + assignment + "'");
    EXPECT_NE(line.find("--set"), std::string::npos) << line;
    EXPECT_NE(line.find("not UTF-8"), std::string::npos) << line;
  }
}

TEST(CliSolidErrors, OutOfRangeOrMistypedParameterIsRefused) {
  Sandbox sandbox;
  expect_refused(sandbox, "solid marble --size 8 -o out --set amplitude=-1");
  expect_refused(sandbox, "solid marble --size 8 -o out --set amplitude=high");
}

TEST(CliSolidErrors, UnreadablePresetIsRefused) {
  Sandbox sandbox;
  expect_refused(sandbox, "solid --size 8 -o out --preset missing.json");
  std::filesystem::create_directory(sandbox.work() / "folder.json");
  expect_refused(sandbox, "solid --size 8 -o out --preset folder.json");
}

TEST(CliSolidErrors, MalformedPresetJsonIsRefused) {
  Sandbox sandbox;
  sandbox.write_file("broken.json", R"({"pattern": "marble", "parameters": {)");
  expect_refused(sandbox, "solid --size 8 -o out --preset broken.json");
}

TEST(CliSolidErrors, PresetWithUnknownTopLevelKeyIsRefused) {
  Sandbox sandbox;
  sandbox.write_file("extra.json", R"({"pattern": "marble", "parameters": {}, "colour": 1})");
  const std::string line = expect_refused(sandbox, "solid --size 8 -o out --preset extra.json");
  EXPECT_NE(line.find("colour"), std::string::npos) << line;
}

TEST(CliSolidErrors, PresetWithUnknownParameterIsRefused) {
  Sandbox sandbox;
  sandbox.write_file("bad.json", R"({"pattern": "marble", "parameters": {"veinz": 2}})");
  expect_refused(sandbox, "solid --size 8 -o out --preset bad.json");
}

TEST(CliSolidErrors, PresetForAnotherPatternIsRefused) {
  Sandbox sandbox;
  sandbox.write_file("marble.json", R"({"pattern": "marble", "parameters": {}})");
  expect_refused(sandbox, "solid wood --size 8 -o out --preset marble.json");
}

TEST(CliSolidErrors, UnwritableOutputFolderIsRefused) {
  Sandbox sandbox;
  sandbox.write_file("somefile", "a regular file");
  const std::string line = expect_refused(sandbox, "solid marble --size 8 -o somefile/sub");
  EXPECT_NE(line.find("somefile"), std::string::npos) << line;
  expect_refused(sandbox, "solid marble --size 8 -o somefile");
}

TEST(CliSolidErrors, MissingOutputOrPatternIsRefused) {
  Sandbox sandbox;
  expect_refused(sandbox, "solid marble --size 8");
  expect_refused(sandbox, "solid --size 8 -o out");
}

TEST(CliSolidErrors, NamesThatAreNotPlainFileNamesAreRefused) {
  Sandbox sandbox;
  expect_refused(sandbox, "solid marble --size 8 -o out --name a/b");
  expect_refused(sandbox, "solid marble --size 8 -o out --name ..");
}

TEST(CliSolidErrors, UnknownOptionsAndSubcommandsAreRefused) {
  Sandbox sandbox;
  expect_refused(sandbox, "solid marble --size 8 -o out --colour red");
  EXPECT_NE(expect_refused(sandbox, "paint").find("unknown subcommand 'paint'"), std::string::npos);
  expect_refused(sandbox, "");
  expect_refused(sandbox, "--threads -1 solid marble --size 8 -o out");
}

}  // namespace
}  // namespace texgen::cli
