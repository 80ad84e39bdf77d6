// `texgen rd <system>`: a reaction-diffusion pattern grown on a periodic square (a tileable
// texture set) or on a mesh's surface (a textured mesh), written through the set writer.

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <tbb/task_arena.h>

#include "global_options.hpp"
#include "memory_limit.hpp"
#include "mtl_option.hpp"
#include "output_folder.hpp"
#include "parameter_overrides.hpp"
#include "pattern_help.hpp"
#include "rd_mesh_run.hpp"
#include "run_manifest.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/core/texture_set.hpp"
#include "texgen/core/tile_domain.hpp"
#include "texgen/surfaces/reaction_diffusion/grid.hpp"
#include "texgen/surfaces/reaction_diffusion/memory.hpp"
#include "write_options.hpp"

namespace texgen::cli {
namespace {

constexpr int kMaxSize = 16384;

struct RdRequest {
  std::string system;
  std::string preset;
  std::vector<std::string> assignments;
  std::string seed;
  double edges_per_wavelength = 0.0;
  int size = 1024;
  bool tileable = false;
  std::string mesh;
  std::string format = "obj";
  std::string mtl = "blender";
  core::TextureSetWriteOptions write;
  std::string output;
  std::string name;
  bool list = false;
};

const procedural::PatternInfo* find_system(const std::string& name) {
  for (const procedural::PatternInfo& info : surfaces::rd::systems()) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

/// The system the command line asks for, with the preset and overrides applied.
surfaces::rd::System resolve_system(const RdRequest& request) {
  std::optional<procedural::Preset> preset;
  if (!request.preset.empty()) preset = surfaces::rd::load_preset(request.preset);
  std::string name = request.system;
  if (name.empty() && preset) name = preset->pattern;
  if (name.empty()) {
    throw core::Error("texgen rd", "no system given; name one of " +
                                       catalog_names(surfaces::rd::systems()) +
                                       " (or give --preset); see texgen rd --list");
  }
  if (preset && !request.system.empty() && preset->pattern != request.system) {
    throw core::Error("--preset " + request.preset,
                      "grows \"" + preset->pattern + "\", not \"" + request.system +
                          "\"; drop the system name or pick a preset of that system");
  }
  nlohmann::json parameters =
      apply_overrides(preset ? preset->parameters : nlohmann::json::object(),
                      parse_assignments(request.assignments));
  if (request.edges_per_wavelength > 0.0) {
    parameters["edges_per_wavelength"] = request.edges_per_wavelength;
  }
  const std::uint64_t seed = parse_seed(request.seed, preset ? preset->seed.value_or(0) : 0);
  surfaces::rd::System system = surfaces::rd::make_system(name, parameters, seed);
  if (preset) system.parameters["preset"] = request.preset;
  return system;
}

void run_grid(const RdRequest& request, const surfaces::rd::System& system,
              const GlobalOptions& global) {
  const std::string name = request.name.empty() ? system.name : request.name;
  core::check_texture_set_name(name);
  require_memory_limit(
      global, "texgen rd " + system.name + " --size " + std::to_string(request.size), request.size,
      "--size", [&](int size) { return surfaces::rd::grid_run_peak_bytes(system, size); });
  OutputFolder output(request.output);
  const auto start = std::chrono::steady_clock::now();
  surfaces::rd::GridPattern grid;
  {
    core::Progress progress("texgen rd " + system.name + " (grow)", system.cascade ? 2000 : 1000,
                            !global.quiet);
    grid = surfaces::rd::grow_on_grid(system, global.threads, progress);
  }
  const std::unique_ptr<core::Field> field = surfaces::rd::make_grid_field(grid, system, 1.0);
  core::TileDomain domain;
  domain.size = request.size;
  domain.region = core::PixelRegion{0, 0, request.size, request.size};
  core::Progress progress("texgen rd " + system.name + " (bake)",
                          static_cast<std::size_t>(request.size), !global.quiet);
  core::TextureSet set = core::bake_tile(*field, domain, global.threads, progress);
  set.name = name;
  nlohmann::json& manifest = set.manifest;
  record_run(manifest, system.seed, true, global);
  manifest["tile_period"] = 1.0;
  nlohmann::json rd = grid.pattern.to_json();
  rd["system"] = system.name;
  rd["grid_cells"] = grid.cells;
  rd["cell_spacing"] = grid.spacing;
  rd["edges_per_wavelength"] = grid.pattern.wavelength / grid.spacing;
  rd["wavelength_texels"] = grid.pattern.wavelength / system.domain * request.size;
  manifest["reaction_diffusion"] = rd;
  tbb::task_arena arena(global.arena_threads());
  arena.execute([&] { core::write_texture_set(set, request.output, request.write); });
  output.keep();
  if (global.quiet) return;
  const surfaces::rd::StepReport& last = grid.pattern.stages.back();
  std::cout << "grew " << system.name << " on a periodic " << grid.cells << "x" << grid.cells
            << " grid (wavelength " << grid.pattern.wavelength << " pattern units, "
            << rd["wavelength_texels"].get<double>() << " texels): " << last.steps << " "
            << last.scheme << " steps, " << (last.steady ? "steady" : "NOT steady") << " (residual "
            << last.residual << ")\n";
  const std::filesystem::path prefix = std::filesystem::path(request.output) / name;
  std::cout << "wrote " << prefix.string() << "_{basecolor,height,normal}.png, " << prefix.string()
            << "_displacement.exr, " << prefix.string() << ".json ("
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
            << " s)\n";
}

void run_rd(const RdRequest& request, const GlobalOptions& global) {
  if (request.list) {
    if (request.system.empty()) {
      std::cout << catalog_details(surfaces::rd::systems(),
                                   procedural::preset_names(surfaces::rd::preset_directory()));
      return;
    }
    const procedural::PatternInfo* info = find_system(request.system);
    if (info == nullptr) {
      throw core::Error("reaction-diffusion system \"" + request.system + "\"",
                        "unknown; valid systems: " + catalog_names(surfaces::rd::systems()));
    }
    std::cout << pattern_details(*info);
    return;
  }
  if (request.output.empty()) throw core::Error("texgen rd", "no output folder; give -o DIR");
  core::check_write_options(request.write);
  const surfaces::rd::System system = resolve_system(request);
  if (request.mesh.empty()) {
    run_grid(request, system, global);
  } else {
    run_rd_on_mesh(RdMeshRequest{request.mesh, request.format, request.mtl, request.write,
                                 request.size, request.output, request.name},
                   system, global);
  }
}

}  // namespace

void register_rd(CLI::App& app, const GlobalOptions& global) {
  auto request = std::make_shared<RdRequest>();
  CLI::App* rd = app.add_subcommand(
      "rd", "Reaction-diffusion pattern (Turk 1991) grown on a periodic square or on a mesh");
  rd->add_option("system", request->system,
                 "System: spots, stripes, gray-scott or cascade; may come from --preset")
      ->type_name("SYSTEM");
  rd->add_option("-o,--output", request->output, "Output folder (created if missing; required)")
      ->type_name("DIR");
  rd->add_option("--name", request->name,
                 "File name prefix (default: the system name, or the mesh's file stem)")
      ->type_name("NAME");
  rd->add_option("--mesh", request->mesh,
                 "Grow the pattern on this mesh's surface and write it textured (atlas built "
                 "when it has no uvs); without it a tileable square is grown")
      ->type_name("FILE");
  rd->add_option("--format", request->format, "Textured mesh format: obj, gltf or ply")
      ->type_name("FORMAT")
      ->capture_default_str();
  add_mtl_option(*rd, request->mtl);
  add_write_options(*rd, request->write);
  rd->add_option("--size", request->size, "Map edge in texels, 1..16384")
      ->type_name("N")
      ->check(CLI::Range(1, kMaxSize))
      ->capture_default_str();
  rd->add_flag("--tileable", request->tileable,
               "The 2D set wraps exactly (it always does: the grid is periodic)");
  rd->add_option("--seed", request->seed, "Perturbation seed, 0..2^64-1 (default: preset or 0)")
      ->type_name("S");
  rd->add_option("--preset", request->preset,
                 "Preset: a JSON file {\"pattern\": SYSTEM, \"seed\", \"parameters\"} or a "
                 "shipped name (see texgen rd --list)")
      ->type_name("FILE|NAME");
  rd->add_option("--set", request->assignments,
                 "Override a parameter, key=value (value as JSON, else as text); repeatable")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  rd->add_option("--edges-per-wavelength", request->edges_per_wavelength,
                 "Simulation resolution: grid cells or mesh edges per predicted wavelength "
                 "(default 10; the same as --set edges_per_wavelength=E)")
      ->type_name("E")
      ->check(CLI::Range(3.0, 64.0));
  rd->add_flag("--list", request->list,
               "Print every system's parameters and the shipped presets (or one system's) and "
               "exit");
  rd->footer([] {
    return "\nSystems:\n" + catalog_summary(surfaces::rd::systems()) +
           "\nThe pattern's wavelength is predicted by linear (Turing) stability analysis and the "
           "simulation\nresolved to --edges-per-wavelength; the manifest records it, the stepping "
           "scheme and why,\nand the steady-state residual. Run `texgen rd --list` for every "
           "parameter.\n";
  });
  rd->callback([request, &global] { run_rd(*request, global); });
}

}  // namespace texgen::cli
