#pragma once
/// \file
/// The job lines of `texgen batch`: one JSON array of a subcommand's arguments per line,
/// read and checked before any job runs.

#include <istream>
#include <optional>
#include <string>
#include <vector>

namespace texgen::cli {

/// One job line, as read.
struct BatchJob {
  int line = 0;                        ///< 1-based line number in the job file
  std::vector<std::string> arguments;  ///< e.g. {"solid", "granite", "-o", "out/a"}
  std::optional<std::string> output;   ///< the -o/--output value, if given
  std::string error;                   ///< non-empty when the line cannot run (why)
};

/// Reads every non-blank line of `input`. A line that is not a JSON array of strings, that
/// does not start with one of `subcommands` (or starts with "batch"), or whose output
/// (-o/--output, compared lexically as absolute paths) is also another job's, gets an
/// `error` naming the line and what would be right; the other jobs are still returned.
std::vector<BatchJob> read_batch_jobs(std::istream& input,
                                      const std::vector<std::string>& subcommands);

}  // namespace texgen::cli
