// --max-memory (issue 14 §4): a job whose estimated peak exceeds the limit is refused in one
// line with nothing written; one that fits runs; and the estimate is not below the peak a
// real run reaches.

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_test_support.hpp"

namespace texgen::cli {
namespace {

using testing::expect_refused;
using testing::Sandbox;

TEST(CliMaxMemory, EachBigJobOverTheLimitIsRefusedInOneLineNamingTheFiguresAndASmallerSize) {
  Sandbox sandbox;
  ASSERT_EQ(sandbox.run("solid marble --size 64 -q -o set").exit_code, 0);
  ASSERT_EQ(sandbox.run("mesh --size 64 -q -o mesh").exit_code, 0);  // the built-in torus
  struct Case {
    std::string arguments;
    std::string hint;
  };
  for (const Case& job :
       // solid streams its maps, so its estimate grows with the width and the thread count
       // only: 204 MiB at 16384 on 2 threads, 182 MiB at 8192.
       {Case{"--threads 2 --max-memory 190M solid marble --size 16384 -o out", "use --size 8192"},
        Case{"mesh --displace --size 4096 --max-memory 1G -o out", "raise --max-memory"},
        Case{"preview set --size 8192 --spp 16 --max-memory 512M -o out.png", "use --size "},
        Case{"--max-memory 1G rd spots --size 16384 -o out", "use --size "},
        Case{"--max-memory 1G rd spots --mesh mesh/torus.obj --size 16384 -o out", "use --size "},
        Case{"--max-memory 1G synth set/marble_basecolor.png --size 8192 -o out", "use --size "},
        Case{"--max-memory 1G synth set/marble_basecolor.png --mesh mesh/torus.obj --size 16384 "
             "-o out",
             "use --size "}}) {
    const std::string line = expect_refused(sandbox, job.arguments);
    EXPECT_NE(line.find("would need about "), std::string::npos) << line;
    EXPECT_NE(line.find(", over --max-memory "), std::string::npos) << line;
    EXPECT_NE(line.find(job.hint), std::string::npos) << line;
  }
}

TEST(CliMaxMemory, JobsWithinTheLimitRun) {
  Sandbox sandbox;
  EXPECT_EQ(sandbox.run("--max-memory 1G solid marble --size 64 -q -o set").exit_code, 0);
  EXPECT_EQ(sandbox.run("--max-memory 1G mesh --size 64 -q -o mesh").exit_code, 0);
  EXPECT_EQ(sandbox.run("--max-memory 1G preview set --size 64 -q -o p.png").exit_code, 0);
}

TEST(CliMaxMemory, MalformedLimitsAreRefused) {
  Sandbox sandbox;
  for (const char* limit : {"lots", "2X", "-1G", "0", "10"}) {
    const std::string line =
        expect_refused(sandbox, std::string("--max-memory ") + limit + " solid marble -o out");
    EXPECT_NE(line.find("--max-memory"), std::string::npos) << line;
  }
}

/// The estimate texgen states when refused: "would need about 166.3 MiB" in bytes, plus the
/// rounding of its last digit.
long double stated_estimate(const std::string& line) {
  const std::string key = "would need about ";
  std::istringstream in(line.substr(line.find(key) + key.size()));
  long double value = 0.0L;
  std::string unit;
  in >> value >> unit;
  long double scale = 1.0L;
  for (const char* name : {"KiB", "MiB", "GiB", "TiB"}) {
    scale *= 1024.0L;
    if (unit.rfind(name, 0) == 0) return (value + 0.05L) * scale;
  }
  ADD_FAILURE() << "no estimate in: " << line;
  return 0.0L;
}

/// Peak resident bytes of `texgen <arguments>` run to its end in `folder`.
long double measured_peak(const Sandbox& sandbox, const std::vector<std::string>& arguments) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(sandbox.work().c_str()) != 0) ::_exit(127);
    std::vector<char*> argv{const_cast<char*>(TEXGEN_EXE)};
    for (const std::string& argument : arguments)
      argv.push_back(const_cast<char*>(argument.c_str()));
    argv.push_back(nullptr);
    ::execv(TEXGEN_EXE, argv.data());
    ::_exit(127);
  }
  int status = 0;
  struct rusage usage {};
  ::wait4(pid, &status, 0, &usage);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << arguments.front();
  return static_cast<long double>(usage.ru_maxrss) * 1024.0L;  // ru_maxrss is in KiB
}

TEST(CliMaxMemory, EstimatesAreAtLeastThePeaksOfRealMidSizeRuns) {
  Sandbox sandbox;
  ASSERT_EQ(sandbox.run("solid marble --size 256 -q -o set").exit_code, 0);
  for (const std::vector<std::string>& job :
       {std::vector<std::string>{"solid", "marble", "--size", "1024", "-q", "-o", "solid"},
        std::vector<std::string>{"mesh", "--size", "512", "-q", "-o", "mesh"},
        std::vector<std::string>{"preview", "set", "--size", "1024", "--spp", "2", "-q", "-o",
                                 "p.png"},
        std::vector<std::string>{"rd", "spots", "--size", "512", "-q", "-o", "rd"},
        std::vector<std::string>{"synth", "set/marble_basecolor.png", "--size", "256", "-q", "-o",
                                 "synth"}}) {
    std::string arguments = "--max-memory 1M";
    for (const std::string& argument : job) arguments += " " + argument;
    const std::string refusal = expect_refused(sandbox, arguments);
    const long double estimate = stated_estimate(refusal);
    const long double peak = measured_peak(sandbox, job);
    EXPECT_GE(estimate, peak) << job.front() << ": estimated " << estimate / 1048576.0L
                              << " MiB, measured " << peak / 1048576.0L << " MiB";
  }
}

}  // namespace
}  // namespace texgen::cli
