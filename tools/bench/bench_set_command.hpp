#pragma once
/// \file
/// `texgen bench set`: how fast a granite texture set is baked and written (in memory and
/// streamed, at a working size and a large one, with the large run's peak memory), the
/// program's start-up, POV-Ray writing the same granite as one PNG, and optionally every
/// PNG and EXR compression level's write time and file size.

#include <CLI/CLI.hpp>

#include "global_options.hpp"

namespace texgen::cli {

/// Adds the `set` subcommand to the `bench` group.
void register_bench_set(CLI::App& bench, const GlobalOptions& global);

}  // namespace texgen::cli
