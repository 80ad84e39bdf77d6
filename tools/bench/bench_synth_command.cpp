// `texgen bench synth`: median wall time of synthesize_plane() at 256^2 and 1024^2, with the
// quality report of each run (keys synth_256_s, synth_1024_s, quality_256, quality_1024),
// optionally every exemplar of a folder at 256^2, and a quality-against-time chart.

#include "bench_synth_command.hpp"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <tbb/task_arena.h>
#include <nlohmann/json.hpp>

#include "bench_timing.hpp"
#include "svg_plot.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/core/text_file.hpp"
#include "texgen/synthesis/exemplar/exemplar.hpp"
#include "texgen/synthesis/plane/synthesize.hpp"
#include "texgen/synthesis/quality/output_quality.hpp"
#include "texgen/synthesis/transfer/synthesized_maps.hpp"

namespace texgen::cli {
namespace {

struct BenchSynthOptions {
  std::string exemplar = "../shared/data/exemplars/pink_marble.png";
  std::string all;  ///< folder: every PNG in it at 256^2
  std::string json_path;
  std::string chart_path;
  int threads = 2;
  int repeats = 3;
};

/// One timed configuration: median seconds and the quality of the last run's output.
struct Run {
  double seconds = 0.0;
  synthesis::OutputQuality quality;
  int levels = 0;
};

Run timed(const synthesis::Exemplar& exemplar, const synthesis::PlaneOptions& options,
          tbb::task_arena& arena, int repeats) {
  synthesis::PlaneSynthesis result;
  Run run;
  run.seconds = bench::median_seconds(repeats, [&] {
    arena.execute(
        [&] { result = synthesis::synthesize_plane(exemplar, options, core::Progress::silent()); });
  });
  run.levels = result.report.levels;
  const OIIO::ImageBuf color = synthesis::transfer_maps(exemplar, result.map).color;
  arena.execute([&] { run.quality = synthesis::measure_output_quality(exemplar.color, color); });
  return run;
}

nlohmann::json run_json(const Run& run) {
  nlohmann::json out = run.quality;
  out["seconds"] = run.seconds;
  out["levels"] = run.levels;
  return out;
}

synthesis::PlaneOptions sized(int size) {
  synthesis::PlaneOptions options;
  options.width = options.height = size;
  return options;
}

void run_bench_synth(const BenchSynthOptions& options, const GlobalOptions& global) {
  if (!options.json_path.empty()) core::require_writable_destination(options.json_path);
  if (!options.chart_path.empty()) core::require_writable_destination(options.chart_path);
  if (!std::filesystem::exists(options.exemplar)) {
    throw core::Error(options.exemplar,
                      "no such exemplar; give --exemplar FILE (the default is a sample of "
                      "../shared/data, run from the checkout)");
  }
  const synthesis::Exemplar exemplar = synthesis::load_exemplar({options.exemplar, {}, {}});
  tbb::task_arena arena(options.threads);
  core::Progress progress("bench synth", 3, !global.quiet);
  const Run small = timed(exemplar, sized(256), arena, options.repeats);
  progress.advance(1);
  const Run large = timed(exemplar, sized(1024), arena, 1);
  progress.advance(1);

  nlohmann::json result = {
      {"exemplar", options.exemplar},   {"exemplar_size", {exemplar.width(), exemplar.height_px()}},
      {"threads", options.threads},     {"repeats_256", options.repeats},
      {"synth_256_s", small.seconds},   {"synth_1024_s", large.seconds},
      {"quality_256", run_json(small)}, {"quality_1024", run_json(large)}};
  std::cout << std::fixed << std::setprecision(4) << "synth from " << options.exemplar << " ("
            << exemplar.width() << "x" << exemplar.height_px() << "), " << options.threads
            << " threads\n"
            << "  256^2   " << small.seconds << " s (median of " << options.repeats
            << ", target <= 0.3 s)  coherence " << std::setprecision(6)
            << small.quality.report.coherence << "  copy_frac_16 "
            << small.quality.report.copy_fraction << "\n"
            << std::setprecision(4) << "  1024^2  " << large.seconds
            << " s (target <= 3 s)  coherence " << std::setprecision(6)
            << large.quality.report.coherence << "  copy_frac_16 "
            << large.quality.report.copy_fraction << " (" << large.quality.measured_on << ")\n";

  if (!options.all.empty()) {
    nlohmann::json rows = nlohmann::json::array();
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(options.all))
      if (entry.path().extension() == ".png") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const std::filesystem::path& file : files) {
      const synthesis::Exemplar each = synthesis::load_exemplar({file, {}, {}});
      const Run run = timed(each, sized(256), arena, 1);
      nlohmann::json row = run_json(run);
      row["exemplar"] = file.stem().string();
      rows.push_back(row);
      std::cout << "  " << std::left << std::setw(12) << file.stem().string() << std::right << " "
                << std::setprecision(3) << run.seconds << " s  coherence " << std::setprecision(6)
                << run.quality.report.coherence << "  copy_frac_16 " << std::setprecision(3)
                << run.quality.report.copy_fraction << "\n";
    }
    result["exemplars_256"] = rows;
  }

  if (!options.chart_path.empty()) {
    bench::LogLogPlot plot;
    plot.title = "Plane synthesis 256^2 from " + exemplar.name +
                 ": coherence (texmetrics' definition) against time";
    plot.x_label = "seconds (" + std::to_string(options.threads) + " threads)";
    plot.y_label = "coherence (lower is better)";
    const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c"};
    const int neighbourhoods[] = {5, 7, 9};
    nlohmann::json sweep = nlohmann::json::array();
    for (int n = 0; n < 3; ++n) {
      plot.series.push_back(
          {"neighbourhood " + std::to_string(neighbourhoods[n]), colours[n], true});
      for (const int iterations : {1, 2, 4, 8}) {
        synthesis::PlaneOptions o = sized(256);
        o.neighbourhood = neighbourhoods[n];
        o.iterations = iterations;
        const Run run = timed(exemplar, o, arena, 1);
        plot.points.push_back({run.seconds, std::max(run.quality.report.coherence, 1e-9),
                               "i" + std::to_string(iterations) + " copy " +
                                   std::to_string(run.quality.report.copy_fraction).substr(0, 4),
                               static_cast<std::size_t>(n)});
        nlohmann::json row = run_json(run);
        row["neighbourhood"] = neighbourhoods[n];
        row["iterations"] = iterations;
        sweep.push_back(row);
      }
    }
    plot.series.push_back({"levels 1..4 (neighbourhood 7, 8 iterations)", "#9467bd", true});
    for (const int levels : {1, 2, 3, 4}) {
      synthesis::PlaneOptions o = sized(256);
      o.levels = levels;
      const Run run = timed(exemplar, o, arena, 1);
      plot.points.push_back({run.seconds, std::max(run.quality.report.coherence, 1e-9),
                             "L" + std::to_string(run.levels), plot.series.size() - 1});
      nlohmann::json row = run_json(run);
      row["levels_asked"] = levels;
      sweep.push_back(row);
    }
    result["chart_runs"] = sweep;
    core::write_text_file_atomically(options.chart_path, bench::render_svg(plot));
    std::cout << "  chart   " << options.chart_path << "\n";
  }
  progress.advance(1);
  if (!options.json_path.empty()) {
    core::write_text_file_atomically(options.json_path, result.dump(2) + "\n");
  }
}

}  // namespace

void register_bench_synth(CLI::App& bench, const GlobalOptions& global) {
  auto options = std::make_shared<BenchSynthOptions>();
  CLI::App* synth = bench.add_subcommand(
      "synth", "Plane synthesis time at 256^2 and 1024^2 and the quality of each output");
  synth->add_option("--exemplar", options->exemplar, "Exemplar image")->capture_default_str();
  synth
      ->add_option("--all", options->all,
                   "Also synthesise 256^2 from every PNG in this folder (time and quality)")
      ->type_name("DIR");
  synth->add_option("--json", options->json_path, "Write every figure as JSON to this file");
  synth
      ->add_option("--chart", options->chart_path,
                   "Write an SVG chart of coherence against time across neighbourhood sizes, "
                   "iterations and levels")
      ->type_name("F.svg");
  synth->add_option("--bench-threads", options->threads, "Worker threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  synth->add_option("--repeats", options->repeats, "Timed runs at 256^2 (median)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  synth->callback([options, &global] { run_bench_synth(*options, global); });
}

}  // namespace texgen::cli
