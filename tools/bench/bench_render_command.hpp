#pragma once
/// \file
/// `texgen bench render`: ray throughput of the preview renderer (1 and 2 threads, the
/// Stanford bunny by default), the wall time of a 1024^2 textured preview, texgen against
/// POV-Ray on the same scene, and the spp and direct-vs-baked charts (docs/benchmarks.md).

#include <CLI/CLI.hpp>

#include "global_options.hpp"

namespace texgen::cli {

/// Adds the `render` subcommand to the `bench` group.
void register_bench_render(CLI::App& bench, const GlobalOptions& global);

}  // namespace texgen::cli
