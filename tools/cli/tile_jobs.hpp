#pragma once
/// \file
/// `--tiles N --emit-jobs F`: one `texgen batch` job line per `--region` tile of the image
/// the command would make, for `texgen stitch` to assemble.

#include <string>
#include <vector>

namespace texgen::cli {

/// What to split and where the job lines go.
struct TileJobsRequest {
  std::vector<std::string> command_line;  ///< the program's argv, as recorded in manifests
  std::string subcommand;                 ///< "solid"
  int size = 0;                           ///< full image edge in pixels
  int tiles_per_side = 0;                 ///< N: N x N tiles
  std::string output;                     ///< -o of the command: tiles go to <output>/tiles/
  std::string jobs_path;                  ///< the JSON-lines file to write
};

/// The subcommand's arguments as given (from `subcommand` on; the global flags before it
/// dropped) without --tiles, --emit-jobs, --region and -o/--output and their values.
/// Throws core::Error when `subcommand` is not in the command line.
std::vector<std::string> tile_job_arguments(const std::vector<std::string>& command_line,
                                            const std::string& subcommand);

/// Writes one job line per tile of core::plan_tiles(size, tiles_per_side) to jobs_path
/// (atomically): the arguments above + `--region X,Y,W,H -o <output>/tiles/<tile folder>`.
/// Returns the number of jobs. Throws core::Error for a bad tile count or an unwritable file.
int emit_tile_jobs(const TileJobsRequest& request);

}  // namespace texgen::cli
