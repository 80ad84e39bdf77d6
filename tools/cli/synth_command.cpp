// `texgen synth EXEMPLAR`: example-based synthesis of a tileable texture set from a sample
// image (and its optional height and normal maps), written through the set writer.

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <tbb/task_arena.h>
#include <glm/geometric.hpp>

#include "global_options.hpp"
#include "memory_limit.hpp"
#include "mtl_option.hpp"
#include "output_folder.hpp"
#include "parameter_overrides.hpp"
#include "run_manifest.hpp"
#include "synth_mesh_run.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/core/staged_files.hpp"
#include "texgen/core/text_file.hpp"
#include "texgen/core/texture_set.hpp"
#include "texgen/core/tile_domain.hpp"
#include "texgen/synthesis/exemplar/exemplar.hpp"
#include "texgen/synthesis/plane/memory.hpp"
#include "texgen/synthesis/plane/settings.hpp"
#include "texgen/synthesis/plane/synthesize.hpp"
#include "texgen/synthesis/quality/output_quality.hpp"
#include "texgen/synthesis/quality/quality_report.hpp"
#include "texgen/synthesis/transfer/synthesized_maps.hpp"
#include "write_options.hpp"

namespace texgen::cli {
namespace {

struct SynthRequest {
  std::string exemplar;
  std::string height;
  std::string normal;
  int size = 256;
  bool tileable = false;
  std::string seed;
  std::vector<std::string> assignments;
  std::string output;
  std::string name;
  bool size_given = false;
  std::string mesh;
  std::string format = "obj";
  std::string mtl = "blender";
  core::TextureSetWriteOptions write;
  double texel_size = 0.0;
  std::string direction = "axis";
  std::string axis = "0,1,0";
  int symmetry = 1;
};

glm::dvec3 parse_axis(const std::string& text) {
  glm::dvec3 axis(0.0);
  char comma1 = 0, comma2 = 0;
  std::istringstream in(text);
  in >> axis.x >> comma1 >> axis.y >> comma2 >> axis.z;
  if (!in || comma1 != ',' || comma2 != ',' || !in.eof() ||
      !(glm::length(axis) > 0.0 && std::isfinite(glm::length(axis)))) {
    throw core::Error("--axis " + text, "give three numbers X,Y,Z, not all zero (e.g. 0,1,0)");
  }
  return axis;
}

void run_synth(const SynthRequest& request, const GlobalOptions& global) {
  if (request.exemplar.empty()) {
    throw core::Error("texgen synth", "no exemplar given; name a sample image (PNG, JPEG, EXR)");
  }
  if (request.output.empty()) throw core::Error("texgen synth", "no output folder; give -o DIR");
  core::check_write_options(request.write);
  const auto start = std::chrono::steady_clock::now();
  synthesis::ExemplarFiles files{request.exemplar, {}, {}};
  if (!request.height.empty()) files.height = request.height;
  if (!request.normal.empty()) files.normal = request.normal;
  const synthesis::Exemplar exemplar = synthesis::load_exemplar(files);

  synthesis::SynthesisSettings settings =
      synthesis::apply_settings({}, parse_assignments(request.assignments));
  if (!request.mesh.empty()) {
    settings.plane.seed = parse_seed(request.seed, 1);
    synthesis::SurfaceOptions surface;
    surface.texel_size = request.texel_size;
    surface.iterations = settings.plane.iterations;
    surface.direction.guide = surfaces::parse_direction_guide(request.direction);
    surface.direction.axis = parse_axis(request.axis);
    surface.direction.symmetry = request.symmetry;
    SynthMeshRequest mesh;
    mesh.mesh = request.mesh;
    mesh.format = request.format;
    mesh.mtl = request.mtl;
    mesh.write = request.write;
    mesh.size = request.size_given ? request.size : 1024;
    mesh.output = request.output;
    mesh.name = request.name;
    mesh.files["exemplar"] = request.exemplar;
    if (!request.height.empty()) mesh.files["height_exemplar"] = request.height;
    if (!request.normal.empty()) mesh.files["normal_exemplar"] = request.normal;
    run_synth_on_mesh(mesh, exemplar, settings, surface, global);
    return;
  }
  settings.plane.width = settings.plane.height = request.size;
  settings.plane.seed = parse_seed(request.seed, 1);
  synthesis::check_plane_options(exemplar, settings.plane);
  const std::string name = request.name.empty() ? exemplar.name : request.name;
  core::check_texture_set_name(name);
  const long double exemplar_texels =
      static_cast<long double>(exemplar.width()) * exemplar.height_px();
  require_memory_limit(
      global, "texgen synth --size " + std::to_string(request.size), request.size, "--size",
      [&](int size) { return synthesis::plane_run_peak_bytes(size, exemplar_texels); });
  OutputFolder output(request.output);

  tbb::task_arena arena(global.arena_threads());
  synthesis::PlaneSynthesis synthesis;
  {
    core::Progress progress(
        "texgen synth " + exemplar.name,
        static_cast<std::size_t>(synthesis::plane_passes(exemplar, settings.plane)), !global.quiet);
    arena.execute(
        [&] { synthesis = synthesis::synthesize_plane(exemplar, settings.plane, progress); });
  }
  for (const std::string& warning : synthesis.report.warnings) {
    std::cerr << "texgen synth: warning: " << warning << "\n";
  }
  synthesis::SynthesizedMaps maps = synthesis::transfer_maps(exemplar, synthesis.map);
  nlohmann::json quality;
  arena.execute([&] { quality = synthesis::measure_output_quality(exemplar.color, maps.color); });
  const std::string height_source = maps.height_source;
  nlohmann::json parameters = synthesis::settings_json(settings);
  parameters["exemplar"] = request.exemplar;
  if (!request.height.empty()) parameters["height_exemplar"] = request.height;
  if (!request.normal.empty()) parameters["normal_exemplar"] = request.normal;
  parameters["seed"] = settings.plane.seed;
  synthesis::MapPlacement placement;
  placement.texel_size = 1.0 / request.size;
  placement.relief = settings.relief;
  const std::unique_ptr<core::Field> field =
      synthesis::make_synthesized_field(std::move(maps), placement, parameters);

  core::TileDomain domain;
  domain.size = request.size;
  core::TextureSet set;
  {
    core::Progress progress("texgen synth (bake)", static_cast<std::size_t>(request.size),
                            !global.quiet);
    set = core::bake_tile(*field, domain, global.threads, progress);
  }
  set.name = name;
  nlohmann::json& manifest = set.manifest;
  record_run(manifest, settings.plane.seed, true, global);
  manifest["tile_period"] = 1.0;
  nlohmann::json synth;
  synth["exemplar_size"] = {exemplar.width(), exemplar.height_px()};
  synth["height_source"] = height_source;
  synth["normal_source"] = exemplar.has_normal() ? "normal map" : "height";
  synth["run"] = synthesis.report;
  synth["quality"] = quality;
  manifest["synthesis"] = synth;
  arena.execute([&] {
    core::StagedFiles staged(request.output);
    core::stage_texture_set(set, staged, request.write);
    const std::string report_file = name + "_quality.json";
    core::detail::write_text_file(quality.dump(2) + "\n", staged.stage(report_file),
                                  staged.final_path(report_file));
    staged.commit();
  });
  output.keep();
  if (global.quiet) return;
  std::cout << "quality: coherence " << quality["coherence"].get<double>() << ", copy_frac_16 "
            << quality["copy_frac_16"].get<double>() << ", completeness "
            << quality["completeness"].get<double>() << " (see " << name << "_quality.json)\n";
  const std::filesystem::path prefix = std::filesystem::path(request.output) / name;
  std::cout << "synthesised " << request.size << "x" << request.size << " from " << exemplar.name
            << " (" << exemplar.width() << "x" << exemplar.height_px() << ", "
            << synthesis.report.levels << " levels, " << synthesis.report.seconds << " s)\n"
            << "wrote " << prefix.string() << "_{basecolor,height,normal}.png, " << prefix.string()
            << "_displacement.exr, " << prefix.string() << ".json ("
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
            << " s)\n";
}

}  // namespace

void register_synth(CLI::App& app, const GlobalOptions& global) {
  auto request = std::make_shared<SynthRequest>();
  CLI::App* synth = app.add_subcommand(
      "synth", "Example-based synthesis: as much of a sample texture as you need, tileable");
  synth->add_option("exemplar", request->exemplar, "Sample image (PNG, JPEG, EXR ...)")
      ->type_name("EXEMPLAR");
  synth
      ->add_option("--height", request->height,
                   "Height map of the sample (same size); without it height comes from the "
                   "synthesised luminance and the manifest says so")
      ->type_name("H.png");
  synth
      ->add_option("--normal", request->normal,
                   "Tangent-space normal map of the sample (same size, OpenGL +Y up)")
      ->type_name("N.png");
  synth->add_option("-o,--output", request->output, "Output folder (created if missing; required)")
      ->type_name("DIR");
  synth->add_option("--name", request->name, "File name prefix (default: the exemplar's stem)")
      ->type_name("NAME");
  CLI::Option* size =
      synth
          ->add_option("--size", request->size,
                       "Output edge in texels, 8..16384 (default 256; with --mesh the atlas "
                       "maps' edge, default 1024)")
          ->type_name("N")
          ->check(CLI::Range(8, 16384));
  synth
      ->add_option("--mesh", request->mesh,
                   "Synthesise over this mesh's surface (OBJ, PLY, OFF, STL, glTF) and bake into "
                   "its atlas: mesh in, textured mesh out")
      ->type_name("FILE");
  synth->add_option("--format", request->format, "Textured mesh format with --mesh: obj, gltf, ply")
      ->type_name("FMT")
      ->capture_default_str();
  add_mtl_option(*synth, request->mtl);
  add_write_options(*synth, request->write);
  synth
      ->add_option("--texel-size", request->texel_size,
                   "With --mesh: object units per exemplar texel (default: the exemplar's width "
                   "spans a third of the mesh's largest extent)")
      ->type_name("S")
      ->check(CLI::PositiveNumber);
  synth
      ->add_option("--direction", request->direction,
                   "With --mesh: what the exemplar's up follows: axis (--axis projected onto the "
                   "surface) or curvature (the least principal curvature direction)")
      ->type_name("GUIDE")
      ->capture_default_str();
  synth->add_option("--axis", request->axis, "With --direction axis: the object-space up, X,Y,Z")
      ->type_name("X,Y,Z")
      ->capture_default_str();
  synth
      ->add_option("--symmetry", request->symmetry,
                   "With --mesh: rotational symmetry of the direction field, 1, 2, 4 or 6 (2 or 4 "
                   "for textures that look alike turned by 180 or 90 degrees: fewer "
                   "singularities)")
      ->type_name("N")
      ->capture_default_str();
  synth->add_flag("--tileable", request->tileable,
                  "The set wraps exactly (it always does: synthesis runs on a torus)");
  synth->add_option("--seed", request->seed, "Seed, 0..2^64-1 (default 1)")->type_name("S");
  synth->add_option("--set", request->assignments, "Override a setting, key=value; repeatable")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  synth->footer([] {
    return "\nSettings (--set key=value):\n" + synthesis::describe_settings() +
           "\nThe result is an exemplar-coordinate map, so colour, height and normal maps are "
           "transferred\nthrough the same map. The same seed gives the same bytes at any "
           "thread count.\n\nQuality report (<name>_quality.json and the manifest; 7x7 patches, "
           "as texmetrics):\n" +
           synthesis::describe_quality_figures() +
           "\nOn a mesh (--mesh) the texture grows over the surface itself, coarse to fine on "
           "remeshed copies\n(vertices 2 texels apart at the finest level), neighbourhoods "
           "gathered in each vertex's tangent\nframe with the exemplar's up along a smooth "
           "direction field; the bake looks each atlas texel\nup on that surface, so seams "
           "cannot show. <name>_quality.json then holds, per level, the\nvertices, "
           "mean_match_error (mean per-element squared difference between each vertex's "
           "gathered\n7x7 neighbourhood and its matched exemplar neighbourhood: an upper bound "
           "of the coherence\nabove) and coherent_edges (share of surface edges inside "
           "continuous exemplar patches), and\nthe direction field's singular faces.\n";
  });
  synth->callback([request, size, &global] {
    request->size_given = size->count() > 0;
    run_synth(*request, global);
  });
}

}  // namespace texgen::cli
