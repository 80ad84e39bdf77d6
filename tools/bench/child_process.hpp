#pragma once
/// \file
/// Timed runs of another program (or of texgen itself) as a child process: wall time and
/// peak resident memory from wait4, output to a log file.

#include <filesystem>
#include <string>
#include <vector>

namespace texgen::bench {

/// What one child run took.
struct ChildRun {
  double wall_seconds = 0.0;  ///< fork to exit
  double peak_mb = 0.0;       ///< the child's maximum RSS (ru_maxrss), MiB
};

/// This executable (/proc/self/exe), to run texgen subcommands as children.
std::filesystem::path self_executable();

/// Runs `argv` (argv[0] the executable path) in `folder` with stdout and stderr to `log`,
/// waits for it and returns its figures. Throws core::Error when it cannot start or exits
/// non-zero (naming the log's last line).
ChildRun run_child(const std::vector<std::string>& argv, const std::filesystem::path& folder,
                   const std::filesystem::path& log);

}  // namespace texgen::bench
