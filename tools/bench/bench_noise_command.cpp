// `texgen bench noise`: measures noise throughput (batch, 2 threads, gradient cost, single
// point, libnoise peer) and optionally the speed-vs-accuracy chart, in one run.

#include "bench_noise_command.hpp"

#include <filesystem>
#include <iostream>
#include <string>
#include <thread>

#include "accuracy_chart.hpp"
#include "noise_bench_report.hpp"
#include "noise_throughput.hpp"
#include "surface_points.hpp"
#include "svg_plot.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/core/text_file.hpp"
#include "texgen/procedural/noise.hpp"
#include "texture_grid.hpp"

namespace texgen::cli {
namespace {

struct BenchNoiseOptions {
  std::string json_path;   ///< "" = no JSON
  std::string chart_path;  ///< "" = no chart
  std::size_t points = std::size_t{1} << 20;
  int repeats = 7;
  int passes = 4;
  int chart_size = 256;
  std::size_t positions = 1000000;
  std::string mesh = "../shared/data/meshes/stanford-bunny.obj";
  bool mesh_given = false;
};

void run_bench_noise(const BenchNoiseOptions& options, const GlobalOptions& global) {
  using namespace texgen::bench;
  const bool with_chart = !options.chart_path.empty();
  if (with_chart) core::require_writable_destination(options.chart_path);
  if (!options.json_path.empty()) core::require_writable_destination(options.json_path);
  // The default mesh is the shared data's bunny when run from the checkout; without it, the
  // built-in torus. A mesh asked for by name must exist.
  std::string surface_mesh = options.mesh;
  if (!std::filesystem::exists(surface_mesh)) {
    if (options.mesh_given) throw core::Error(options.mesh, "no such mesh; give --mesh FILE");
    surface_mesh.clear();
  }
  // Progress units: one per timed round of the throughput workloads (twice: the grid, then
  // the other positions); with the chart, one for its reference and one per method.
  const auto chart_steps = with_chart ? bench::chart_methods().size() + 1 : 0;
  core::Progress progress(
      "bench noise", 2 * static_cast<std::size_t>(options.repeats) + chart_steps, !global.quiet);

  NoiseBenchResult result;
  result.points = options.points;
  result.repeats = options.repeats;
  result.batch_passes = options.passes;
  result.threads_available = std::thread::hardware_concurrency();
  result.simd_target = procedural::active_simd_target();

  const ThroughputSetup setup{options.repeats, 4096, options.passes};
  const TextureGrid grid = make_texture_grid(options.points);
  result.throughput =
      measure_throughput(fbm4_spec(), grid, setup, [&progress] { progress.advance(1); });

  result.positions_points = options.positions;
  const TextureGrid odd_grid = make_texture_grid(options.positions);
  const SurfacePoints surface = atlas_texel_points(surface_mesh, options.positions);
  result.surface_source = surface.source;
  result.surface_atlas_size = surface.atlas_size;
  const auto sets = measure_point_sets(fbm4_spec(), {&odd_grid, &surface.points}, setup,
                                       [&progress] { progress.advance(1); });
  result.grid = sets[0];
  result.surface = sets[1];

  if (with_chart) {
    result.chart_scene.size = options.chart_size;
    result.chart_scene.repeats = options.repeats;
    result.chart = run_accuracy_chart(result.chart_scene, progress);
  }

  std::cout << format_table(result) << std::flush;
  if (with_chart)
    core::write_text_file_atomically(options.chart_path, render_svg(chart_plot(result)));
  if (!options.json_path.empty()) {
    core::write_text_file_atomically(options.json_path, to_json(result).dump(2) + "\n");
  }
}

}  // namespace

void register_bench_noise(CLI::App& bench, const GlobalOptions& global) {
  auto options = std::make_shared<BenchNoiseOptions>();
  CLI::App* noise = bench.add_subcommand(
      "noise",
      "Noise throughput (batch 1/2 threads, gradient cost, single point; a 1000-wide grid and "
      "a mesh surface's texel positions) against libnoise; "
      "with --chart, speed against accuracy of point sampling, supersampling, band-limiting");
  noise->add_option("--json", options->json_path, "Write every figure as JSON to this file");
  noise->add_option("--chart", options->chart_path,
                    "Render the speed-vs-accuracy chart to this SVG file");
  noise->add_option("--points", options->points, "Points per throughput measurement")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 26))
      ->capture_default_str();
  noise->add_option("--repeats", options->repeats, "Timed runs per measurement (median)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  noise
      ->add_option("--passes", options->passes,
                   "Walks of the point grid per timed round of each batch workload (a longer "
                   "round than the 2-thread arena's wake-up)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  noise
      ->add_option("--positions", options->positions,
                   "Points of the other two throughput sets: a grid of this many points, "
                   "ceil(sqrt(N)) wide (1000 x 1000 by default: blocks of a row straddle "
                   "lattice cells), and as many texel positions of the --mesh surface's uv atlas")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 24))
      ->capture_default_str();
  noise
      ->add_option("--mesh", options->mesh,
                   "Mesh whose atlas texel positions are the surface set (default: the Stanford "
                   "bunny of ../shared/data, run from the checkout; without it the built-in torus)")
      ->each([options](const std::string&) { options->mesh_given = true; });
  noise->add_option("--chart-size", options->chart_size, "Chart image edge, pixels")
      ->check(CLI::Range(8, 4096))
      ->capture_default_str();
  noise->callback([options, &global] { run_bench_noise(*options, global); });
}

}  // namespace texgen::cli
