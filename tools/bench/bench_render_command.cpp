// `texgen bench render`: runs every renderer measurement in one go, prints the figures beside
// their targets and optionally writes JSON, SVG charts and comparison images.

#include "bench_render_command.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "bench_render_charts.hpp"
#include "bench_render_comparison.hpp"
#include "bench_render_preview.hpp"
#include "bench_render_rays.hpp"
#include "bench_render_report.hpp"
#include "bench_render_scenes.hpp"
#include "svg_plot.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/core/text_file.hpp"
#include "texgen/core/texture_set.hpp"
#include "texgen/surfaces/preview/output.hpp"

namespace texgen::cli {
namespace {

namespace fs = std::filesystem;

struct BenchRenderOptions {
  std::string mesh = "../shared/data/meshes/stanford-bunny.obj";
  std::string json_path;          ///< "" = no JSON
  std::string images;             ///< "" = no images
  std::string chart_spp_path;     ///< "" = no spp chart
  std::string chart_direct_path;  ///< "" = no direct chart
  int repeats = 5;
  int ray_size = 1024;
  int preview_size = 1024;
  int map_size = 2048;
  int compare_size = 512;
  int compare_repeats = 3;
  std::string povray;
  bool no_install = false;
  int chart_size = 512;
  int reference_spp = 256;
  std::vector<int> bake_sizes{256, 512, 1024, 2048};
};

/// The mesh's short name for titles: "sphere", or the file's stem ("stanford-bunny").
std::string mesh_name(const std::string& mesh) {
  return mesh == "sphere" ? mesh : fs::path(mesh).stem().string();
}

void run_bench_render(const BenchRenderOptions& options, const GlobalOptions& global) {
  using namespace texgen::bench;
  const auto start = std::chrono::steady_clock::now();
  for (const std::string& path :
       {options.json_path, options.chart_spp_path, options.chart_direct_path}) {
    if (!path.empty()) core::require_writable_destination(path);
  }
  if (!options.images.empty()) core::prepare_output_folder(options.images);
  const bool spp_chart = !options.chart_spp_path.empty();
  const bool direct_chart = !options.chart_direct_path.empty();

  BenchRenderResult result;
  result.mesh = options.mesh;
  result.repeats = options.repeats;
  result.threads_available = std::thread::hardware_concurrency();
  result.load_before = load_average();
  TexturedBenchScene scene =
      make_textured_bench_scene(load_bench_mesh(options.mesh), options.map_size);
  result.triangles = scene.scene->triangle_count();
  result.map_size = scene.map_size;
  result.atlas_seconds = scene.atlas_seconds;
  result.bake_seconds = scene.bake_seconds;

  const std::size_t steps = 2 * static_cast<std::size_t>(options.repeats) +
                            static_cast<std::size_t>(options.compare_repeats) +
                            (spp_chart ? 7u : 0u) +
                            (direct_chart ? 3u + options.bake_sizes.size() : 0u);
  core::Progress progress("bench render", steps, !global.quiet);
  const auto step = [&progress] { progress.advance(1); };

  result.rays = measure_ray_throughput(*scene.scene, scene.camera, options.ray_size,
                                       scene.lights.lights.front().position, options.repeats, step);
  PreviewTiming preview = time_preview(scene, options.preview_size, options.repeats, step);
  result.preview = {preview.size, preview.seconds, preview.primary_rays, preview.shadow_rays};
  if (!options.images.empty()) {
    result.preview_image =
        fs::path(options.images) / ("preview_" + mesh_name(options.mesh) + ".png");
    surfaces::write_preview(preview.frame, result.preview_image);
  }

  ComparisonOptions comparison;
  comparison.size = options.compare_size;
  comparison.repeats = options.compare_repeats;
  comparison.povray = options.povray;
  comparison.install = !options.no_install;
  comparison.images = options.images;
  result.comparison = compare_with_povray(comparison, step);
  if (!result.comparison.povray_seconds) {
    std::cerr << "bench render: povray_s is null: " << result.comparison.povray_note << "\n";
  }

  if (spp_chart) {
    result.spp_chart =
        run_spp_chart(scene, options.chart_size, options.reference_spp, options.repeats, step);
  }
  if (direct_chart) {
    result.direct_chart = run_direct_chart(scene, options.chart_size, options.reference_spp,
                                           options.bake_sizes, options.repeats, step);
  }
  result.load_after = load_average();
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::cout << format_table(result) << std::flush;
  const std::string name = mesh_name(options.mesh);
  if (spp_chart) {
    core::write_text_file_atomically(options.chart_spp_path,
                                     render_svg(spp_plot(*result.spp_chart, name)));
  }
  if (direct_chart) {
    core::write_text_file_atomically(options.chart_direct_path,
                                     render_svg(direct_plot(*result.direct_chart, name)));
  }
  if (!options.json_path.empty()) {
    core::write_text_file_atomically(options.json_path, to_json(result).dump(2) + "\n");
  }
}

}  // namespace

void register_bench_render(CLI::App& bench, const GlobalOptions& global) {
  auto options = std::make_shared<BenchRenderOptions>();
  CLI::App* render = bench.add_subcommand(
      "render",
      "Preview renderer: Mrays/s (1 and 2 threads), a 1024^2 textured preview, texgen vs "
      "POV-Ray on the same scene; with --chart-spp / --chart-direct, speed against accuracy");
  render->add_option("--mesh", options->mesh, "Mesh file, or the built-in sphere")
      ->type_name("FILE|sphere")
      ->capture_default_str();
  render->add_option("--json", options->json_path, "Write every figure as JSON to this file")
      ->type_name("F.json");
  render
      ->add_option("--images", options->images,
                   "Folder for the preview image and texgen | POV-Ray side by side (PNG)")
      ->type_name("DIR");
  render
      ->add_option("--chart-spp", options->chart_spp_path,
                   "SVG chart: RMS error against time for 1..32 spp vs a --reference-spp image")
      ->type_name("F.svg");
  render
      ->add_option("--chart-direct", options->chart_direct_path,
                   "SVG chart: direct mode against baked maps of each --bake-sizes (time and "
                   "RMS difference from direct at --reference-spp)")
      ->type_name("F.svg");
  render->add_option("--repeats", options->repeats, "Timed runs per measurement (median)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  render->add_option("--ray-size", options->ray_size, "Frame edge of the ray probes, pixels")
      ->check(CLI::Range(8, 8192))
      ->capture_default_str();
  render->add_option("--preview-size", options->preview_size, "Frame edge of the timed preview")
      ->check(CLI::Range(8, 8192))
      ->capture_default_str();
  render->add_option("--map-size", options->map_size, "Texels per side of the baked marble maps")
      ->check(CLI::Range(16, 16384))
      ->capture_default_str();
  render->add_option("--compare-size", options->compare_size, "Frame edge of the POV-Ray scene")
      ->check(CLI::Range(8, 8192))
      ->capture_default_str();
  render
      ->add_option("--compare-repeats", options->compare_repeats,
                   "Timed runs of each of texgen and POV-Ray (median)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  render->add_option("--povray", options->povray, "POV-Ray executable (default: povray on PATH)")
      ->type_name("FILE");
  render->add_flag("--no-install", options->no_install,
                   "Never run apt-get to install a missing POV-Ray (root only)");
  render->add_option("--chart-size", options->chart_size, "Frame edge of the charts' renders")
      ->check(CLI::Range(8, 4096))
      ->capture_default_str();
  render
      ->add_option("--reference-spp", options->reference_spp,
                   "Samples per pixel of the charts' references")
      ->check(CLI::Range(1, 4096))
      ->capture_default_str();
  render->add_option("--bake-sizes", options->bake_sizes, "Map sizes of the direct chart")
      ->delimiter(',')
      ->check(CLI::Range(16, 16384))
      ->capture_default_str();
  render->callback([options, &global] { run_bench_render(*options, global); });
}

}  // namespace texgen::cli
