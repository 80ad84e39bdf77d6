// tile_job_arguments / emit_tile_jobs: the command line rewritten once per tile.

#include "tile_jobs.hpp"

#include <algorithm>
#include <array>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "command_line.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/text_file.hpp"
#include "texgen/core/tile_plan.hpp"

namespace texgen::cli {

namespace {

/// Options that take a value and are rewritten per tile (or mean nothing inside a job).
constexpr std::array<const char*, 5> kDroppedOptions = {"--tiles", "--emit-jobs", "--region",
                                                        "--output", "-o"};

bool dropped_with_value(const std::string& argument) {
  return std::any_of(kDroppedOptions.begin(), kDroppedOptions.end(),
                     [&](const char* option) { return argument == option; });
}

bool dropped_inline(const std::string& argument) {
  for (const char* option : kDroppedOptions) {
    const std::string prefix = std::string(option) + "=";
    if (argument.rfind(prefix, 0) == 0) return true;
  }
  return argument.size() > 2 && argument.rfind("-o", 0) == 0 && argument[1] == 'o';  // "-oDIR"
}

}  // namespace

std::vector<std::string> tile_job_arguments(const std::vector<std::string>& command_line,
                                            const std::string& subcommand) {
  const std::vector<GlobalFlag> global = global_flags();
  std::size_t i = 1;
  while (i < command_line.size() && command_line[i] != subcommand) {
    const std::string& argument = command_line[i];
    const auto flag = std::find_if(global.begin(), global.end(),
                                   [&](const GlobalFlag& f) { return argument == f.name; });
    i += flag != global.end() && flag->takes_value ? 2 : 1;
  }
  if (i >= command_line.size()) {
    throw core::Error("--emit-jobs", "cannot find `" + subcommand + "` in the command line");
  }
  std::vector<std::string> arguments;
  for (; i < command_line.size(); ++i) {
    const std::string& argument = command_line[i];
    if (dropped_with_value(argument)) {
      ++i;
    } else if (!dropped_inline(argument)) {
      arguments.push_back(argument);
    }
  }
  return arguments;
}

int emit_tile_jobs(const TileJobsRequest& request) {
  if (request.output.empty()) {
    throw core::Error("--emit-jobs", "needs -o DIR: the tiles are written to DIR/tiles/");
  }
  const std::vector<core::PlannedTile> tiles =
      core::plan_tiles(request.size, request.tiles_per_side);
  core::require_writable_destination(request.jobs_path);
  const std::vector<std::string> base =
      tile_job_arguments(request.command_line, request.subcommand);
  std::string text;
  for (const core::PlannedTile& tile : tiles) {
    std::vector<std::string> job = base;
    const core::PixelRegion& r = tile.region;
    job.insert(job.end(),
               {"--region",
                std::to_string(r.x) + "," + std::to_string(r.y) + "," + std::to_string(r.width) +
                    "," + std::to_string(r.height),
                "-o", (std::filesystem::path(request.output) / "tiles" / tile.folder).string()});
    text += nlohmann::json(job).dump() + "\n";
  }
  core::write_text_file_atomically(request.jobs_path, text);
  return static_cast<int>(tiles.size());
}

}  // namespace texgen::cli
