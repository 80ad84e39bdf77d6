// `texgen batch` job lines as cli::read_batch_jobs reads them: it never throws (a bad line
// becomes that job's error), every line is either runnable (a subcommand first, not batch) or
// carries an error, and no two runnable jobs share a (non-empty) output.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "batch_jobs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::string> subcommands = {"solid",   "mesh",  "rd",    "synth",
                                                       "preview", "bench", "batch", "stitch"};
  std::istringstream input(std::string(reinterpret_cast<const char*>(data), size));
  const std::vector<texgen::cli::BatchJob> jobs = texgen::cli::read_batch_jobs(input, subcommands);
  std::set<std::string> outputs;
  for (const texgen::cli::BatchJob& job : jobs) {
    if (!job.error.empty()) continue;
    if (job.arguments.empty() || job.arguments.front() == "batch") std::abort();
    // An empty -o is the job's own error to report when it runs (no output folder): it takes
    // no part in the clash check (finding 7), so several jobs may carry one.
    if (job.output && !job.output->empty() && !outputs.insert(*job.output).second) std::abort();
  }
  return 0;
}
