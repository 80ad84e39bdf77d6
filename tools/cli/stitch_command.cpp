// `texgen stitch DIR -o OUT`: tile sets (from `--region` jobs) assembled into one set.

#include <iostream>
#include <memory>
#include <string>

#include <tbb/task_arena.h>

#include "global_options.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/texture_set_stitch.hpp"

namespace texgen::cli {

namespace {

struct StitchRequest {
  std::string tiles;
  std::string output;
};

void run_stitch(const StitchRequest& request, const GlobalOptions& global) {
  if (request.output.empty()) {
    throw core::Error("texgen stitch", "no output folder; give -o DIR");
  }
  tbb::task_arena arena(global.arena_threads());
  core::StitchedSet stitched;
  arena.execute([&] {
    stitched = core::stitch_texture_set(request.tiles, request.output,
                                        {{"command_line", global.command_line}});
  });
  if (!global.quiet) {
    std::cout << "wrote " << stitched.manifest_path.string() << " and its maps (" << stitched.size
              << "x" << stitched.size << " px from " << stitched.tiles << " tiles)\n";
  }
}

}  // namespace

void register_stitch(CLI::App& app, const GlobalOptions& global) {
  auto request = std::make_shared<StitchRequest>();
  CLI::App* stitch = app.add_subcommand(
      "stitch",
      "Assemble tile sets (one per subfolder of DIR, written with --region, e.g. by the jobs "
      "of `texgen solid --tiles N --emit-jobs F`) into one texture set");
  stitch->add_option("tiles", request->tiles, "Folder whose subfolders hold one tile set each")
      ->type_name("DIR")
      ->required();
  stitch
      ->add_option("-o,--output", request->output,
                   "Output folder for the whole set (maps equal the whole image's byte for "
                   "byte; created if missing; required)")
      ->type_name("OUT");
  stitch->footer(
      "\nThe tiles must come from one command but for --region, cover the image exactly "
      "once and hold every map; anything else is refused before a file is written. Memory "
      "stays at a few rows per map whatever the image size.\n");
  stitch->callback([request, &global] { run_stitch(*request, global); });
}

}  // namespace texgen::cli
