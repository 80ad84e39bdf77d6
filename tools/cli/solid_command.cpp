// `texgen solid <pattern>`: a solid texture (marble, granite, wood, ...) baked over a 2D
// tile and written as a texture set.

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <tbb/task_arena.h>

#include "global_options.hpp"
#include "memory_limit.hpp"
#include "output_folder.hpp"
#include "pattern_help.hpp"
#include "region_option.hpp"
#include "run_manifest.hpp"
#include "solid_field_options.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/memory_budget.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/core/staged_files.hpp"
#include "texgen/core/texture_set.hpp"
#include "texgen/core/texture_set_stream.hpp"
#include "texgen/core/tile_domain.hpp"
#include "texgen/procedural/solid.hpp"
#include "tile_jobs.hpp"
#include "write_options.hpp"

namespace texgen::cli {

namespace {

constexpr int kMaxSize = 32768;

/// What the command line asked for, as parsed by CLI11.
struct SolidRequest {
  std::string pattern;
  int size = 1024;
  bool tileable = false;
  double tile_period = 0.0;
  SolidFieldRequest field;  ///< pattern is taken from `pattern` above
  std::string region;
  int tiles = 0;          ///< --tiles N: N x N region jobs (with --emit-jobs)
  std::string emit_jobs;  ///< --emit-jobs F: write the tile jobs to F instead of rendering
  double extent = 1.0;
  std::string output;
  std::string name;
  bool list = false;
  const CLI::Option* tile_period_option = nullptr;
  core::TextureSetWriteOptions write;
};

/// `value` as %g ("0", "1.5", "nan") for messages.
std::string number_text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

/// The tile period in object units: --tile-period, else the extent with --tileable, else 0.
double resolve_tile_period(const SolidRequest& request) {
  if (request.tile_period_option->count() > 0) {
    if (!std::isfinite(request.tile_period) || request.tile_period <= 0.0) {
      throw core::Error("--tile-period " + number_text(request.tile_period),
                        "must be a finite period > 0 in object units");
    }
    return request.tile_period;
  }
  return request.tileable ? request.extent : 0.0;
}

/// True when the image wraps: the extent is a whole number of periods.
bool image_wraps(double extent, double period) {
  if (period <= 0.0) {
    return false;
  }
  const double periods = extent / period;
  return std::round(periods) >= 1.0 && std::abs(periods - std::round(periods)) <= 1e-9 * periods;
}

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

/// --tiles N --emit-jobs F: the job lines instead of the image.
void emit_jobs(const SolidRequest& request, const GlobalOptions& global) {
  if (request.tiles == 0 || request.emit_jobs.empty()) {
    throw core::Error(request.tiles == 0 ? "--emit-jobs" : "--tiles",
                      "go together: --tiles N --emit-jobs F writes one job per tile to F");
  }
  if (!request.region.empty()) {
    throw core::Error("--tiles with --region",
                      "--tiles splits the whole image into regions itself; drop --region");
  }
  const int jobs = emit_tile_jobs({global.command_line, "solid", request.size, request.tiles,
                                   request.output, request.emit_jobs});
  if (!global.quiet) {
    std::cout << "wrote " << request.emit_jobs << " (" << jobs << " jobs, " << request.tiles << "x"
              << request.tiles << " tiles of the " << request.size
              << " px image); run them with `texgen batch " << request.emit_jobs
              << "` (or GNU parallel, docs/scale-out.md), then `texgen stitch "
              << (std::filesystem::path(request.output) / "tiles").string() << " -o "
              << request.output << "`\n";
  }
}

/// "basecolor 5.9 MB, height 6.8 MB, normal 5.7 MB, displacement 16.8 MB" from "file_bytes".
std::string files_text(const nlohmann::json& bytes) {
  std::string text;
  for (const char* key : {"basecolor", "height", "normal", "displacement"}) {
    char figure[64];
    std::snprintf(figure, sizeof figure, "%s%s %.1f MB", text.empty() ? "" : ", ", key,
                  bytes.at(key).get<double>() / 1e6);
    text += figure;
  }
  return text;
}

void run_solid(const SolidRequest& request, const GlobalOptions& global) {
  if (request.list) {
    if (request.pattern.empty()) {
      std::cout << all_pattern_details();
      return;
    }
    const procedural::PatternInfo* pattern = find_pattern(request.pattern);
    if (pattern == nullptr) {
      throw core::Error("solid pattern \"" + request.pattern + "\"",
                        "unknown; valid patterns: " + pattern_names());
    }
    std::cout << pattern_details(*pattern);
    return;
  }
  // Everything is checked before any work or output.
  if (request.output.empty()) {
    throw core::Error("texgen solid", "no output folder; give -o DIR");
  }
  if (!std::isfinite(request.extent) || request.extent <= 0.0) {
    throw core::Error("--extent " + number_text(request.extent),
                      "must be a finite tile edge > 0 in object units");
  }
  if (request.tiles > 0 || !request.emit_jobs.empty()) {
    emit_jobs(request, global);
    return;
  }
  core::TileDomain domain;
  domain.size = request.size;
  domain.extent = request.extent;
  if (!request.region.empty()) {
    domain.region = parse_region(request.region);
    check_region_inside(domain.region, request.size);
  } else {
    domain.region = core::PixelRegion{0, 0, request.size, request.size};
  }

  core::check_write_options(request.write);
  const core::PixelRegion region = domain.region;
  const int threads =
      global.threads == 0 ? tbb::this_task_arena::max_concurrency() : global.threads;
  require_memory_limit(global, "texgen solid --size " + std::to_string(request.size), request.size,
                       "--size", [&](int size) {
                         return core::streamed_texture_set_peak_bytes(
                             std::min(region.width, size), std::min(region.height, size), threads);
                       });

  const auto setup_start = std::chrono::steady_clock::now();
  SolidFieldRequest field_request = request.field;
  field_request.pattern = request.pattern;
  const SolidFieldChoice choice =
      resolve_solid_field(field_request, resolve_tile_period(request), "texgen solid");
  const std::string& pattern = choice.pattern;
  const std::string name = request.name.empty() ? pattern : request.name;
  core::check_texture_set_name(name);
  OutputFolder output(request.output);

  core::Progress progress("texgen solid " + pattern, static_cast<std::size_t>(domain.region.height),
                          !global.quiet);
  // Baked and written band by band: the maps are never whole in memory.
  core::StagedFiles staged(request.output);
  core::TextureSetStream stream(staged, name, region.width, region.height,
                                choice.field->height_amplitude(), request.write);
  nlohmann::json manifest =
      core::bake_tile_into(*choice.field, domain, global.threads, progress, stream);
  record_run(manifest, choice.seed, image_wraps(domain.extent, resolve_tile_period(request)),
             global);
  manifest["tile_period"] = resolve_tile_period(request);
  manifest["timings_ms"]["setup"] = choice.setup_ms;
  if (choice.preset) {
    manifest["preset"] = request.field.preset;
  }
  const nlohmann::json written = stream.finish(manifest);
  staged.commit();
  output.keep();
  if (!global.quiet) {
    const std::filesystem::path prefix = std::filesystem::path(request.output) / name;
    std::cout << "wrote " << prefix.string() << "_{basecolor,height,normal}.png, "
              << prefix.string() << "_displacement.exr, " << prefix.string() << ".json ("
              << domain.region.width << "x" << domain.region.height << " px, "
              << files_text(written.at("file_bytes")) << ", "
              << static_cast<long>(milliseconds_since(setup_start)) << " ms)\n";
  }
}

}  // namespace

void register_solid(CLI::App& app, const GlobalOptions& global) {
  auto request = std::make_shared<SolidRequest>();
  CLI::App* solid = app.add_subcommand(
      "solid", "Solid texture (marble, granite, wood, cells, clouds) as a texture set");
  solid
      ->add_option("pattern", request->pattern,
                   "Pattern name (see the list below); may come from --preset instead")
      ->type_name("PATTERN");
  solid
      ->add_option("-o,--output", request->output,
                   "Output folder for <name>_basecolor.png, _height.png, _normal.png, "
                   "_displacement.exr and <name>.json; created if missing (required)")
      ->type_name("DIR");
  solid->add_option("--name", request->name, "File name prefix (default: the pattern name)")
      ->type_name("NAME");
  solid->add_option("--size", request->size, "Image edge in pixels, 1..32768")
      ->type_name("N")
      ->check(CLI::Range(1, kMaxSize))
      ->capture_default_str();
  solid->add_option("--extent", request->extent, "Tile edge in object units (> 0)")
      ->type_name("E")
      ->capture_default_str();
  solid->add_flag("--tileable", request->tileable,
                  "Make the tile wrap seamlessly (period = the extent)");
  request->tile_period_option =
      solid
          ->add_option("--tile-period", request->tile_period,
                       "Exact period in x and y in object units, e.g. extent/4 for 4x4 "
                       "repeats (implies tiling; default: the extent with --tileable)")
          ->type_name("P");
  add_solid_field_options(*solid, request->field);
  add_write_options(*solid, request->write);
  solid
      ->add_option("--region", request->region,
                   "Render only x,y,width,height (pixels, origin top-left) of the full image; "
                   "equals that crop of the full image bit for bit")
      ->type_name("X,Y,W,H");
  solid
      ->add_option("--tiles", request->tiles,
                   "With --emit-jobs: split the image into N x N --region tiles, one job each "
                   "(1..64 per side), to run with `texgen batch` or GNU parallel and assemble "
                   "with `texgen stitch DIR/tiles -o DIR`")
      ->type_name("N")
      ->check(CLI::Range(1, 64));
  solid
      ->add_option("--emit-jobs", request->emit_jobs,
                   "With --tiles: write the tile jobs (JSON lines, as `texgen batch` reads) to F "
                   "and render nothing; each job writes its tile to DIR/tiles/tile_rR_cC")
      ->type_name("F.jsonl");
  solid->add_flag("--list", request->list,
                  "Print every pattern's parameters (name, kind, range, unit, default) and the "
                  "shipped presets, or only those of the pattern given, and exit");
  solid->footer([request] {
    if (const procedural::PatternInfo* pattern = find_pattern(request->pattern)) {
      return "\n" + pattern_details(*pattern);
    }
    return "\nPatterns:\n" + pattern_summary() +
           "\nRun `texgen solid <pattern> --help` for a pattern's parameters, or "
           "`texgen solid --list` for all of them.\n";
  });
  solid->callback([request, &global] { run_solid(*request, global); });
}

}  // namespace texgen::cli
