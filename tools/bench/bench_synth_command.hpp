#pragma once
/// \file
/// `texgen bench synth`: plane synthesis time at 256^2 and 1024^2 from one exemplar (default
/// a 128^2 sample of ../shared/data), the quality figures of each run, and a chart of quality
/// against time across neighbourhood sizes, levels and iterations.

#include <CLI/CLI.hpp>

#include "global_options.hpp"

namespace texgen::cli {

/// Adds the `synth` subcommand to the `bench` group.
void register_bench_synth(CLI::App& bench, const GlobalOptions& global);

}  // namespace texgen::cli
