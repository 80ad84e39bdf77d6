#pragma once
/// \file
/// `texgen bench rd`: reaction-diffusion throughput (grid stencil and mesh kernel against
/// plain references, one thread), spots on the Stanford bunny to steady state (time, spot
/// count against linear theory), and optionally the error-against-time chart.

#include <CLI/CLI.hpp>

#include "global_options.hpp"

namespace texgen::cli {

/// Adds the `rd` subcommand to the `bench` group.
void register_bench_rd(CLI::App& bench, const GlobalOptions& global);

}  // namespace texgen::cli
