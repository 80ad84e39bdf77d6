// `texgen bench ...`: the benchmark subcommand group. Each benchmark registers itself here.

#include <CLI/CLI.hpp>

#include "bench_mesh_command.hpp"
#include "bench_noise_command.hpp"
#include "bench_rd_command.hpp"
#include "bench_render_command.hpp"
#include "bench_set_command.hpp"
#include "bench_synth_command.hpp"
#include "global_options.hpp"

namespace texgen::cli {

void register_bench(CLI::App& app, const GlobalOptions& global) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks: speed, and speed against accuracy");
  bench->require_subcommand(1);
  register_bench_noise(*bench, global);
  register_bench_mesh(*bench, global);
  register_bench_render(*bench, global);
  register_bench_rd(*bench, global);
  register_bench_synth(*bench, global);
  register_bench_set(*bench, global);
}

}  // namespace texgen::cli
