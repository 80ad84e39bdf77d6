#pragma once
/// \file
/// `texgen bench noise`: noise throughput against libnoise, and the speed-vs-accuracy chart.

#include <memory>

#include <CLI/CLI.hpp>

#include "global_options.hpp"

namespace texgen::cli {

/// Adds the `noise` subcommand to the `bench` group.
void register_bench_noise(CLI::App& bench, const GlobalOptions& global);

}  // namespace texgen::cli
