// `texgen bench set`: the texture set writer's figures (issue 12, section 2), each the median
// of repeated runs on the shared machine, in one JSON object.

#include "bench_set_command.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <tbb/task_arena.h>
#include <nlohmann/json.hpp>

#include "bench_render_povray.hpp"
#include "bench_render_report.hpp"
#include "bench_set_povray.hpp"
#include "bench_timing.hpp"
#include "child_process.hpp"
#include "solid_field_options.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/core/staged_files.hpp"
#include "texgen/core/text_file.hpp"
#include "texgen/core/texture_set.hpp"
#include "texgen/core/texture_set_stream.hpp"
#include "texgen/core/tile_domain.hpp"

namespace texgen::cli {
namespace {

namespace fs = std::filesystem;

struct BenchSetOptions {
  std::string json_path;  ///< "" = no JSON
  int size = 2048;        ///< the working size: bake, write, streamed and process runs
  int large_size = 8192;  ///< the large streamed run (wall and peak memory), 0 = skipped
  int repeats = 5;
  bool levels = false;  ///< also every PNG level and EXR compression at `size`
  std::string povray;
  bool no_install = false;
};

/// A scratch folder under the system's temporary folder, removed on destruction.
class Scratch {
 public:
  Scratch()
      : path_(fs::temp_directory_path() / ("texgen_bench_set_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::unique_ptr<core::Field> granite() {
  SolidFieldRequest request;
  request.pattern = "granite";
  return resolve_solid_field(request, 0.0, "texgen bench set").field;
}

std::uint64_t total_bytes(const nlohmann::json& manifest) {
  std::uint64_t total = 0;
  for (const auto& [key, value] : manifest.at("file_bytes").items())
    total += value.get<std::uint64_t>();
  return total;
}

/// The streamed bake + write of `solid`, in this process; returns the written manifest.
nlohmann::json streamed_set(const core::Field& field, int size, int threads, const fs::path& dir,
                            const core::TextureSetWriteOptions& options) {
  core::prepare_output_folder(dir);
  core::StagedFiles staged(dir);
  core::TextureSetStream stream(staged, "granite", size, size, field.height_amplitude(), options);
  const nlohmann::json manifest =
      core::bake_tile_into(field, {.size = size}, threads, core::Progress::silent(), stream);
  nlohmann::json written = stream.finish(manifest);
  staged.commit();
  return written;
}

/// Median seconds and the files' bytes of write_texture_set(set) with `options`.
std::pair<double, std::uint64_t> time_write(const core::TextureSet& set, int threads, int repeats,
                                            const fs::path& dir,
                                            const core::TextureSetWriteOptions& options) {
  tbb::task_arena arena(threads == 0 ? tbb::task_arena::automatic : threads);
  const double seconds = bench::median_seconds(
      repeats, [&] { arena.execute([&] { core::write_texture_set(set, dir, options); }); });
  std::uint64_t bytes = 0;
  for (const char* suffix : {"_basecolor.png", "_height.png", "_normal.png", "_displacement.exr"}) {
    bytes += fs::file_size(dir / (set.name + suffix));
  }
  return {seconds, bytes};
}

nlohmann::json level_table(const core::TextureSet& set, int threads, int repeats,
                           const fs::path& dir) {
  nlohmann::json png = nlohmann::json::array();
  nlohmann::json exr = nlohmann::json::array();
  const auto map_bytes = [&](const char* suffix) {
    return fs::file_size(dir / (set.name + suffix));
  };
  for (int level = 0; level <= 9; ++level) {
    core::TextureSetWriteOptions options;
    options.png_compression = level;
    const double seconds = time_write(set, threads, repeats, dir, options).first;
    png.push_back({{"level", level},
                   {"write_s", seconds},
                   {"basecolor_bytes", map_bytes("_basecolor.png")},
                   {"height_bytes", map_bytes("_height.png")},
                   {"normal_bytes", map_bytes("_normal.png")}});
    std::fprintf(stderr, "bench set: png level %d %.3f s\n", level, seconds);
  }
  for (const char* compression : {"none", "rle", "zips", "zip", "piz"}) {
    core::TextureSetWriteOptions options;
    options.exr_compression = compression;
    const double seconds = time_write(set, threads, repeats, dir, options).first;
    exr.push_back({{"compression", compression},
                   {"write_s", seconds},
                   {"displacement_bytes", map_bytes("_displacement.exr")}});
    std::fprintf(stderr, "bench set: exr %s %.3f s\n", compression, seconds);
  }
  return {{"png", png}, {"exr", exr}};
}

void run_bench_set(const BenchSetOptions& options, const GlobalOptions& global) {
  if (!options.json_path.empty()) core::require_writable_destination(options.json_path);
  if (options.size < 1 || options.size > 32768 || options.large_size < 0 ||
      options.large_size > 32768) {
    throw core::Error("texgen bench set",
                      "--size and --large-size must be from 1 to 32768 "
                      "(--large-size 0 skips the large run)");
  }
  if (options.repeats < 1) throw core::Error("--repeats", "must be >= 1");
  const int threads =
      global.threads == 0 ? static_cast<int>(std::thread::hardware_concurrency()) : global.threads;
  const std::string load_before = bench::load_average();
  const Scratch scratch;
  const fs::path self = bench::self_executable();
  const std::string edge = std::to_string(options.size);
  const std::unique_ptr<core::Field> field = granite();

  // The large set as a command of its own: wall and peak memory. First, while this process
  // is small: a child's ru_maxrss counts the pages it shared with its parent before exec.
  bench::ChildRun large;
  if (options.large_size > 0) {
    large =
        bench::run_child({self.string(), "--threads", std::to_string(threads), "--quiet", "solid",
                          "granite", "--size", std::to_string(options.large_size), "-o", "large"},
                         scratch.path(), scratch.path() / "large.log");
    fs::remove_all(scratch.path() / "large");
  }
  // Start-up: the whole process for `texgen --version`.
  std::vector<double> startup;
  for (int r = 0; r < options.repeats; ++r) {
    startup.push_back(bench::run_child({self.string(), "--version"}, scratch.path(),
                                       scratch.path() / "version.log")
                          .wall_seconds);
  }
  // Bake to memory, then write that set: the two halves apart.
  core::TextureSet set;
  const double bake = bench::median_seconds(options.repeats, [&] {
    set = core::bake_tile(*field, {.size = options.size}, global.threads, core::Progress::silent());
  });
  set.name = "granite";
  const auto [write, write_bytes] =
      time_write(set, global.threads, options.repeats, scratch.path() / "memory", {});
  // Streamed: bake and write together, as `texgen solid` does (start-up excluded).
  nlohmann::json streamed_manifest;
  const double wall = bench::median_seconds(options.repeats, [&] {
    streamed_manifest =
        streamed_set(*field, options.size, global.threads, scratch.path() / "streamed", {});
  });
  // The whole command, start-up included.
  std::vector<double> process;
  const std::vector<std::string> solid_args{self.string(), "--threads", std::to_string(threads),
                                            "--quiet",     "solid",     "granite",
                                            "--size",      edge,        "-o",
                                            "process"};
  for (int r = 0; r < options.repeats; ++r) {
    process.push_back(
        bench::run_child(solid_args, scratch.path(), scratch.path() / "solid.log").wall_seconds);
  }
  // POV-Ray writing the same granite as one PNG.
  const bench::PovrayLocation povray = bench::locate_povray(options.povray, !options.no_install);
  nlohmann::json povray_s = nullptr;
  std::vector<double> povray_runs;
  if (povray.executable) {
    for (int r = 0; r < options.repeats; ++r) {
      povray_runs.push_back(
          bench::time_povray_granite(*povray.executable, scratch.path(), options.size, threads));
    }
    povray_s = bench::median(povray_runs);
  }
  nlohmann::json levels = nullptr;
  if (options.levels) {
    levels = level_table(set, global.threads, options.repeats, scratch.path() / "levels");
  }

  const std::string key = "set_" + edge;
  const std::string large_key = "set_" + std::to_string(options.large_size);
  nlohmann::json result = {
      {key + "_bake_s", bake},
      {key + "_write_s", write},
      {key + "_wall_s", wall},
      {key + "_process_s", bench::median(process)},
      {key + "_bytes", total_bytes(streamed_manifest)},
      {"startup_s", bench::median(startup)},
      {"povray_" + edge + "_s", povray_s},
      {"povray_note", povray.note},
      {"file_bytes", streamed_manifest.at("file_bytes")},
      {"compression", streamed_manifest.at("compression")},
      {"threads", threads},
      {"repeats", options.repeats},
      {"load_average_before", load_before},
      {"load_average_after", bench::load_average()},
  };
  if (options.large_size > 0) {
    result[large_key + "_wall_s"] = large.wall_seconds;
    result[large_key + "_peak_mb"] = large.peak_mb;
  }
  if (options.levels) result["levels"] = levels;

  char summary[1024];
  std::snprintf(summary, sizeof summary,
                "bench set: granite %dx%d on %d threads, median of %d (load %s -> %s)\n"
                "  bake %.3f s, write %.3f s (in memory); bake + write streamed %.3f s; whole "
                "command %.3f s; files %.1f MB\n"
                "  %dx%d: %.2f s, peak %.0f MiB\n  start-up (texgen --version) %.3f s\n",
                options.size, options.size, threads, options.repeats, load_before.c_str(),
                bench::load_average().c_str(), bake, write, wall, bench::median(process),
                static_cast<double>(total_bytes(streamed_manifest)) / 1e6, options.large_size,
                options.large_size, large.wall_seconds, large.peak_mb, bench::median(startup));
  std::cout << summary;
  if (povray.executable) {
    std::printf("  POV-Ray writing the same granite as one %dx%d PNG: %.3f s\n", options.size,
                options.size, povray_s.get<double>());
  } else {
    std::cout << "  POV-Ray: " << povray.note << "\n";
  }
  if (!options.json_path.empty()) {
    core::write_text_file_atomically(options.json_path, result.dump(2) + "\n");
  }
}

}  // namespace

void register_bench_set(CLI::App& bench, const GlobalOptions& global) {
  auto options = std::make_shared<BenchSetOptions>();
  CLI::App* command = bench.add_subcommand(
      "set", "Texture set bake and write speed (granite), start-up, POV-Ray writing the same");
  command->add_option("--json", options->json_path, "Write the figures as JSON to FILE")
      ->type_name("FILE");
  command->add_option("--size", options->size, "Working set edge in pixels")
      ->type_name("N")
      ->capture_default_str();
  command
      ->add_option("--large-size", options->large_size,
                   "Edge of the large set, run once as its own command (0 = skip)")
      ->type_name("N")
      ->capture_default_str();
  command->add_option("--repeats", options->repeats, "Timed runs per figure (median)")
      ->type_name("N")
      ->capture_default_str();
  command->add_flag("--levels", options->levels,
                    "Also time every --png-compression level and --exr-compression at --size");
  command->add_option("--povray", options->povray, "POV-Ray executable (default: PATH)")
      ->type_name("PATH");
  command->add_flag("--no-install", options->no_install,
                    "Do not apt-get install povray when it is missing");
  command->callback([options, &global] { run_bench_set(*options, global); });
}

}  // namespace texgen::cli
