// `texgen batch JOBS.jsonl|-`: many jobs in one process (start-up paid once), one JSON
// result line per job on stdout.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "batch_jobs.hpp"
#include "command_line.hpp"
#include "global_options.hpp"
#include "texgen/core/error.hpp"

namespace texgen::cli {

namespace {

struct BatchRequest {
  std::string jobs;
  bool fail_fast = false;
  bool keep_going = false;
};

std::vector<BatchJob> read_jobs(const std::string& source) {
  if (source == "-") return read_batch_jobs(std::cin, subcommand_names());
  std::ifstream file(source);
  if (!file) {
    throw core::Error("job file " + source,
                      "cannot be read; give a JSON-lines file or - for stdin");
  }
  return read_batch_jobs(file, subcommand_names());
}

nlohmann::json result_line(const BatchJob& job, const CommandOutcome& outcome, double seconds) {
  nlohmann::json result = {{"line", job.line},
                           {"arguments", job.arguments},
                           {"ok", outcome.exit_code == 0},
                           {"exit_code", outcome.exit_code},
                           {"seconds", seconds}};
  if (job.output) result["output"] = *job.output;
  if (outcome.exit_code != 0) result["error"] = outcome.error;
  return result;
}

/// While alive, what a job prints on stdout goes to stderr: stdout carries the result lines.
class JobOutputToStderr {
 public:
  JobOutputToStderr() : saved_(std::cout.rdbuf(std::cerr.rdbuf())) {}
  ~JobOutputToStderr() { std::cout.rdbuf(saved_); }
  JobOutputToStderr(const JobOutputToStderr&) = delete;
  JobOutputToStderr& operator=(const JobOutputToStderr&) = delete;

 private:
  std::streambuf* saved_;
};

void run_batch(const BatchRequest& request, const GlobalOptions& global) {
  const std::vector<BatchJob> jobs = read_jobs(request.jobs);
  if (request.fail_fast) {
    const auto bad = std::find_if(jobs.begin(), jobs.end(),
                                  [](const BatchJob& job) { return !job.error.empty(); });
    if (bad != jobs.end()) {
      const auto count = std::count_if(jobs.begin(), jobs.end(),
                                       [](const BatchJob& job) { return !job.error.empty(); });
      throw core::Error(bad->error, "--fail-fast: nothing run; " + std::to_string(count) +
                                        " bad job line(s) in " + request.jobs);
    }
  }
  int failed = 0;
  int index = 0;
  for (const BatchJob& job : jobs) {
    ++index;
    const auto start = std::chrono::steady_clock::now();
    CommandOutcome outcome;
    if (!job.error.empty()) {
      outcome = {2, job.error};
    } else {
      if (!global.quiet && isatty(fileno(stderr)) != 0) {
        std::cerr << "texgen batch: job " << index << "/" << jobs.size() << " (line " << job.line
                  << "): " << job.arguments.front() << "\n";
      }
      const JobOutputToStderr redirect;
      outcome = run_command_line(job.arguments, global);
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << result_line(job, outcome, seconds).dump() << std::endl;
    if (outcome.exit_code == 0) continue;
    ++failed;
    std::cerr << "texgen batch: job line " << job.line << " failed: " << outcome.error << "\n";
    if (request.fail_fast) break;
  }
  if (failed > 0) {
    throw core::Error("texgen batch " + request.jobs, std::to_string(failed) + " of " +
                                                          std::to_string(jobs.size()) +
                                                          " job(s) failed; see the result lines");
  }
}

}  // namespace

void register_batch(CLI::App& app, const GlobalOptions& global) {
  auto request = std::make_shared<BatchRequest>();
  CLI::App* batch = app.add_subcommand(
      "batch",
      "Run many jobs in one process (start-up paid once): one JSON array of a subcommand's "
      "arguments per line, e.g. [\"solid\", \"granite\", \"--size\", \"512\", \"-o\", "
      "\"out/g\"]");
  batch->add_option("jobs", request->jobs, "Job file (JSON lines), or - for standard input")
      ->type_name("JOBS.jsonl")
      ->required();
  auto* fail_fast =
      batch->add_flag("--fail-fast", request->fail_fast,
                      "Stop at the first failed job, and run nothing if any line is malformed");
  batch
      ->add_flag("--keep-going", request->keep_going,
                 "Run every job whatever the others do (the default)")
      ->excludes(fail_fast);
  batch->footer(
      "\nEach job prints one result line on stdout: {\"line\", \"arguments\", \"ok\", "
      "\"exit_code\", \"seconds\", \"output\", \"error\"}; what a job itself prints goes "
      "to stderr. Jobs inherit the global flags given "
      "before `batch` (--threads, --quiet, --max-memory) and may add their own. Two jobs with "
      "the same -o are refused. The exit status is non-zero when any job failed.\n");
  batch->callback([request, &global] { run_batch(*request, global); });
}

}  // namespace texgen::cli
