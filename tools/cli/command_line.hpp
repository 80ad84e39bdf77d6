#pragma once
/// \file
/// One texgen command line, parsed and run in this process: what `main` does for argv and
/// what `texgen batch` does for every job line.

#include <string>
#include <vector>

#include "global_options.hpp"

namespace texgen::cli {

/// How a command line ended.
struct CommandOutcome {
  int exit_code = 0;  ///< 0 on success; 2 for a usage error, 1 for a failed run
  std::string error;  ///< the one-line error when exit_code != 0 (no "texgen: " prefix)
};

/// Parses `arguments` (argv without the program name) with every subcommand registered
/// and runs the chosen one. Global flags start from `defaults` (a batch passes its own);
/// the manifests' command line is defaults.command_line's first element (the program as
/// invoked; "texgen" if empty) followed by `arguments`.
/// --help and --version print to stdout and succeed. Never throws: every failure becomes
/// the outcome's one-line error.
CommandOutcome run_command_line(const std::vector<std::string>& arguments,
                                const GlobalOptions& defaults);

/// A flag of the top level, given before the subcommand ("-q", "--threads", ...).
struct GlobalFlag {
  std::string name;  ///< as typed: "-q", "--quiet", "--threads"
  bool takes_value = false;
};

/// Every top-level flag of the application as make_application registers it (each name
/// apart), so code that rewrites command lines needs no list of its own.
std::vector<GlobalFlag> global_flags();

/// The subcommands a command line may start with ("solid", "mesh", ...).
std::vector<std::string> subcommand_names();

/// `message` with line breaks replaced by spaces: errors are printed on one line.
std::string one_line(std::string message);

}  // namespace texgen::cli
