#pragma once
/// \file
/// `texgen bench mesh`: UV atlas and atlas bake time on a real mesh (the Stanford bunny by
/// default) into marble maps.

#include <CLI/CLI.hpp>

#include "global_options.hpp"

namespace texgen::cli {

/// Adds the `mesh` subcommand to the `bench` group.
void register_bench_mesh(CLI::App& bench, const GlobalOptions& global);

}  // namespace texgen::cli
