// `texgen bench rd`: the throughput figures, the bunny run and (with --chart) the accuracy
// chart, printed as a table and written as JSON (keys grid_cups_1t, grid_reference_cups_1t,
// mesh_vups_1t, mesh_reference_vups_1t, bunny_spots_s, predicted_spots, measured_spots, ...).

#include "bench_rd_command.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "rd_accuracy_chart.hpp"
#include "rd_bunny.hpp"
#include "rd_throughput.hpp"
#include "svg_plot.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/core/text_file.hpp"

namespace texgen::cli {
namespace {

struct BenchRdOptions {
  std::string mesh = "../shared/data/meshes/stanford-bunny.obj";
  std::string json_path;
  std::string chart_path;
  int grid_size = 512;
  double mesh_vertices = 100000.0;
  int repeats = 7;
  int bunny_repeats = 3;
  int threads = 2;
  bool quick = false;
  bool bunny = true;
};

nlohmann::json throughput_json(const bench::RdThroughput& t) {
  return {{"kernel", t.kernel},
          {"cells", t.cells},
          {"steps", t.steps},
          {"updates_per_second", t.updates_per_second},
          {"reference_updates_per_second", t.reference_updates_per_second},
          {"library_csr_updates_per_second", t.csr_updates_per_second},
          {"cpu_time_updates_per_second", t.cpu_updates_per_second},
          {"cpu_time_reference_updates_per_second", t.cpu_reference_updates_per_second},
          {"ratio", t.updates_per_second / t.reference_updates_per_second},
          {"max_relative_difference", t.max_relative_difference}};
}

std::string line(const char* label, const bench::RdThroughput& t, const char* unit) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer,
                "  %-5s %-12s %9.3g %s/s  reference %9.3g  ratio %.2f  (cpu time: %.3g vs "
                "%.3g; library csr %.3g; max rel. diff %.1e)\n",
                label, t.kernel.c_str(), t.updates_per_second, unit, t.reference_updates_per_second,
                t.updates_per_second / t.reference_updates_per_second, t.cpu_updates_per_second,
                t.cpu_reference_updates_per_second, t.csr_updates_per_second,
                t.max_relative_difference);
  return buffer;
}

std::string bunny_line(const bench::RdSpotsRun& bunny, int threads) {
  const nlohmann::json& stage = bunny.report["stages"].back();
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "  bunny spots: %.2f s on %d threads (cpu time %.2f s; stepping %.2f s; %s, %ld %s "
                "steps, dt %.3g, "
                "residual %.2g), %d simulation vertices, %d spots vs %.1f predicted (%+.1f%%)\n",
                bunny.seconds, threads, bunny.cpu_seconds, bunny.simulate_seconds,
                stage["steady"].get<bool>() ? "steady" : "NOT steady", stage["steps"].get<long>(),
                stage["scheme"].get<std::string>().c_str(), stage["dt"].get<double>(),
                stage["residual"].get<double>(), bunny.report["simulation_vertices"].get<int>(),
                bunny.measured_spots, bunny.predicted_spots,
                100.0 * (bunny.measured_spots / bunny.predicted_spots - 1.0));
  return buffer;
}

void run_bench_rd(BenchRdOptions options, const GlobalOptions& global) {
  if (!options.json_path.empty()) core::require_writable_destination(options.json_path);
  if (!options.chart_path.empty()) core::require_writable_destination(options.chart_path);
  if (!std::filesystem::exists(options.mesh)) {
    throw core::Error(options.mesh,
                      "no such mesh; give --mesh FILE (the default is the Stanford bunny of "
                      "../shared/data, run from the checkout)");
  }
  if (options.quick) options.repeats = 3, options.bunny_repeats = 1;
  const bool with_chart = !options.chart_path.empty();
  if (!options.bunny) options.bunny_repeats = 0;
  core::Progress progress("bench rd",
                          static_cast<std::size_t>(2 * options.repeats + 2) +
                              static_cast<std::size_t>(options.bunny_repeats) +
                              (with_chart ? bench::rd_chart_runs(options.quick) : 0),
                          !global.quiet);
  auto tick = [&progress] { progress.advance(1); };
  const long grid_steps = 200;
  const bench::RdThroughput grid =
      bench::measure_grid_throughput(options.grid_size, grid_steps, options.repeats, tick);
  tick();
  const bench::RdMeshDomain domain = bench::remeshed_domain(options.mesh, options.mesh_vertices);
  const bench::RdThroughput mesh =
      bench::measure_mesh_throughput(domain.op, domain.positions, 40, options.repeats, tick);
  tick();
  bench::RdSpotsRun bunny;
  if (options.bunny) {
    bunny = bench::run_spots_on_mesh(options.mesh, options.threads, options.bunny_repeats);
    progress.advance(static_cast<std::size_t>(options.bunny_repeats));
  }
  bench::RdChart chart;
  if (with_chart) chart = bench::run_rd_chart(options.quick, tick);

  nlohmann::json result = {
      {"grid_cups_1t", grid.updates_per_second},
      {"grid_reference_cups_1t", grid.reference_updates_per_second},
      {"mesh_vups_1t", mesh.updates_per_second},
      {"mesh_reference_vups_1t", mesh.reference_updates_per_second},
      {"bunny_spots_s", nullptr},
      {"predicted_spots", nullptr},
      {"measured_spots", nullptr},
      {"grid", throughput_json(grid)},
      {"mesh", throughput_json(mesh)},
      {"repeats", options.repeats},
      {"quick", options.quick},
  };
  if (with_chart) result["chart"] = bench::to_json(chart);
  std::cout << "reaction-diffusion, 1 thread, median of " << options.repeats << "\n"
            << line("grid", grid, "cell-updates") << line("mesh", mesh, "vertex-updates");
  if (options.bunny) {
    result["bunny_spots_s"] = bunny.seconds;
    result["predicted_spots"] = bunny.predicted_spots;
    result["measured_spots"] = bunny.measured_spots;
    result["bunny"] = {{"mesh", options.mesh},
                       {"threads", options.threads},
                       {"repeats", options.bunny_repeats},
                       {"simulate_s", bunny.simulate_seconds},
                       {"cpu_s", bunny.cpu_seconds},
                       {"count_error", bunny.measured_spots / bunny.predicted_spots - 1.0},
                       {"growth", bunny.report}};
    std::cout << bunny_line(bunny, options.threads);
  }
  std::cout << std::flush;
  if (with_chart) {
    core::write_text_file_atomically(options.chart_path,
                                     bench::render_svg(bench::chart_plot(chart)));
  }
  if (!options.json_path.empty()) {
    core::write_text_file_atomically(options.json_path, result.dump(2) + "\n");
  }
}

}  // namespace

void register_bench_rd(CLI::App& bench, const GlobalOptions& global) {
  auto options = std::make_shared<BenchRdOptions>();
  CLI::App* rd = bench.add_subcommand(
      "rd",
      "Reaction-diffusion: grid and mesh kernel throughput against plain references (1 "
      "thread), spots on the bunny to steady state; with --chart, error against time");
  rd->add_option("--json", options->json_path, "Write every figure as JSON to this file");
  rd->add_option("--chart", options->chart_path,
                 "Render the error-against-time chart (explicit vs IMEX, 4..20 edges per "
                 "wavelength) to this SVG file");
  rd->add_option("--mesh", options->mesh, "Mesh for the spots run and the mesh throughput")
      ->capture_default_str();
  rd->add_option("--grid-size", options->grid_size, "Grid edge in cells for the grid throughput")
      ->check(CLI::Range(8, 4096))
      ->capture_default_str();
  rd->add_option("--mesh-vertices", options->mesh_vertices,
                 "About this many vertices for the mesh throughput's remeshed surface")
      ->check(CLI::Range(1000.0, 2e6))
      ->capture_default_str();
  rd->add_option("--repeats", options->repeats, "Timed rounds per throughput (median)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  rd->add_option("--bunny-repeats", options->bunny_repeats, "Timed spots runs (median)")
      ->check(CLI::Range(1, 20))
      ->capture_default_str();
  rd->add_option("--bench-threads", options->threads, "Threads for the spots run")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  rd->add_flag("--quick", options->quick,
               "A quicker run: 3 rounds, one spots run, a smaller chart");
  rd->add_flag("!--no-bunny", options->bunny, "Skip the spots run (its keys are then null)");
  rd->callback([options, &global] { run_bench_rd(*options, global); });
}

}  // namespace texgen::cli
