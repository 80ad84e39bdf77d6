// `texgen bench mesh`: median wall time of build_atlas() and bake_atlas() on one mesh
// (default: the Stanford bunny of ../shared/data) into a marble texture set, plus the atlas
// figures (charts, packing, L2 stretch, seam length), as a table and optionally JSON (keys
// atlas_s, bake_s, ...).

#include "bench_mesh_command.hpp"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>

#include <tbb/task_arena.h>
#include <nlohmann/json.hpp>

#include "bench_timing.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/core/scaled_field.hpp"
#include "texgen/core/text_file.hpp"
#include "texgen/procedural/solid.hpp"
#include "texgen/surfaces/atlas/uv_atlas.hpp"
#include "texgen/surfaces/bake/atlas_bake.hpp"
#include "texgen/surfaces/io/import.hpp"
#include "texgen/surfaces/mesh/repair.hpp"
#include "texgen/surfaces/texturing/textured_mesh.hpp"

namespace texgen::cli {
namespace {

struct BenchMeshOptions {
  std::string mesh = "../shared/data/meshes/stanford-bunny.obj";
  std::string json_path;
  int size = 2048;
  int padding = surfaces::AtlasOptions{}.padding_texels;
  bool skip_bake = false;
  int threads = 2;
  int repeats = 5;
};

void run_bench_mesh(const BenchMeshOptions& options, const GlobalOptions& global) {
  if (!options.json_path.empty()) core::require_writable_destination(options.json_path);
  if (!std::filesystem::exists(options.mesh)) {
    throw core::Error(options.mesh,
                      "no such mesh; give --mesh FILE (the default is the "
                      "Stanford bunny of ../shared/data, run from the checkout)");
  }
  surfaces::SurfaceMesh input = surfaces::import_mesh(options.mesh);
  surfaces::repair(input);
  const surfaces::ObjectFrame frame = surfaces::unit_object_frame(input);
  const core::ScaledField field(procedural::make_solid("marble", nlohmann::json::object(), {}),
                                frame.origin, frame.scale);
  core::Progress progress("bench mesh", 2 * static_cast<std::size_t>(options.repeats + 1),
                          !global.quiet);

  surfaces::AtlasOptions atlas_options;
  atlas_options.map_size = options.size;
  atlas_options.padding_texels = options.padding;
  surfaces::SurfaceMesh atlased;
  surfaces::AtlasReport report;
  tbb::task_arena arena(options.threads);
  const double atlas_s = bench::median_seconds(options.repeats, [&] {
    atlased = input;
    arena.execute(
        [&] { report = surfaces::build_atlas(atlased, atlas_options, core::Progress::silent()); });
    progress.advance(1);
  });

  surfaces::AtlasBakeOptions bake_options;
  bake_options.size = options.size;
  std::size_t covered = 0;
  const double bake_s = options.skip_bake ? 0.0 : bench::median_seconds(options.repeats, [&] {
    arena.execute([&] {
      const surfaces::AtlasBake bake = surfaces::bake_atlas(
          field, atlased, bake_options, options.threads, core::Progress::silent());
      covered = bake.covered_texels;
    });
    progress.advance(1);
  });

  const nlohmann::json result = {
      {"mesh", options.mesh},
      {"vertices", input.mesh.n_vertices()},
      {"faces", input.mesh.n_faces()},
      {"map_size", options.size},
      {"threads", options.threads},
      {"repeats", options.repeats},
      {"atlas_s", atlas_s},
      {"bake_s", bake_s},
      {"total_s", atlas_s + bake_s},
      {"charts", report.charts},
      {"flipped_triangles", report.flipped_triangles},
      {"l2_stretch", report.l2_stretch},
      {"packing_efficiency", report.packing_efficiency},
      {"seam_length", report.seam_length},
      {"padding_texels", options.padding},
      {"texels_per_unit", report.texels_per_unit},
      {"covered_texels", covered},
  };
  std::cout << std::fixed << std::setprecision(3) << "mesh " << options.mesh << ": "
            << input.mesh.n_faces() << " faces, " << options.size << "^2 marble, "
            << options.threads << " threads, median of " << options.repeats << "\n"
            << "  atlas  " << atlas_s << " s  (" << report.charts << " charts, stretch "
            << std::setprecision(4) << report.l2_stretch << std::setprecision(3) << ", packing "
            << report.packing_efficiency << ", seam length " << report.seam_length << ", "
            << report.flipped_triangles << " flipped, padding " << options.padding << ")\n";
  if (!options.skip_bake) {
    std::cout << "  bake   " << bake_s << " s  (" << covered << " texels covered)\n"
              << "  total  " << atlas_s + bake_s << " s  (target <= 3 s)\n";
  }
  if (!options.json_path.empty()) {
    core::write_text_file_atomically(options.json_path, result.dump(2) + "\n");
  }
}

}  // namespace

void register_bench_mesh(CLI::App& bench, const GlobalOptions& global) {
  auto options = std::make_shared<BenchMeshOptions>();
  CLI::App* mesh = bench.add_subcommand(
      "mesh",
      "UV atlas and atlas bake time of a mesh (default: the Stanford bunny) into "
      "marble maps");
  mesh->add_option("--mesh", options->mesh, "Mesh file")->capture_default_str();
  mesh->add_option("--json", options->json_path, "Write every figure as JSON to this file");
  mesh->add_option("--size", options->size, "Map edge in texels")
      ->check(CLI::Range(16, 16384))
      ->capture_default_str();
  mesh->add_option("--padding", options->padding, "Atlas padding between charts, texels")
      ->check(CLI::Range(0, 4096))
      ->capture_default_str();
  mesh->add_flag("--skip-bake", options->skip_bake, "Time the atlas only");
  mesh->add_option("--bench-threads", options->threads, "Worker threads for the bake")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  mesh->add_option("--repeats", options->repeats, "Timed runs per measurement (median)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  mesh->callback([options, &global] { run_bench_mesh(*options, global); });
}

}  // namespace texgen::cli
