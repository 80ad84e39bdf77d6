#pragma once
/// \file
/// Options every subcommand shares, and the registration hook each subcommand file provides.

#include <string>
#include <vector>

#include <tbb/task_arena.h>
#include <CLI/CLI.hpp>

namespace texgen::cli {

/// Set by the top-level flags before any subcommand runs.
struct GlobalOptions {
  bool quiet = false;  ///< --quiet: no progress on stderr
  int threads = 0;     ///< --threads N: worker threads, 0 = all cores
  /// --max-memory SIZE as given ("2G"); empty = no limit. See require_memory_limit().
  std::string max_memory_text;
  /// The program's arguments as given (argv), recorded in manifests.
  std::vector<std::string> command_line;

  /// The concurrency of a tbb::task_arena for `threads`: tbb::task_arena::automatic for 0.
  int arena_threads() const { return threads == 0 ? tbb::task_arena::automatic : threads; }
};

/// Each subcommand file defines one of these; main.cpp calls them all. A subcommand's
/// callback does its work and throws core::Error (or std::exception) on failure.
void register_solid(CLI::App& app, const GlobalOptions& global);
void register_bench(CLI::App& app, const GlobalOptions& global);
void register_mesh(CLI::App& app, const GlobalOptions& global);
void register_preview(CLI::App& app, const GlobalOptions& global);
void register_rd(CLI::App& app, const GlobalOptions& global);
void register_synth(CLI::App& app, const GlobalOptions& global);
void register_batch(CLI::App& app, const GlobalOptions& global);
void register_stitch(CLI::App& app, const GlobalOptions& global);

}  // namespace texgen::cli
