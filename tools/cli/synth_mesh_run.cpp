#include "synth_mesh_run.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>

#include <tbb/task_arena.h>

#include "memory_limit.hpp"
#include "output_folder.hpp"
#include "run_manifest.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/core/staged_files.hpp"
#include "texgen/core/text_file.hpp"
#include "texgen/surfaces/io/import.hpp"
#include "texgen/surfaces/texturing/textured_mesh.hpp"
#include "texgen/synthesis/surface/memory.hpp"
#include "texgen/synthesis/transfer/surface_field.hpp"

namespace texgen::cli {

void run_synth_on_mesh(const SynthMeshRequest& request, const synthesis::Exemplar& exemplar,
                       const synthesis::SynthesisSettings& settings,
                       synthesis::SurfaceOptions options, const GlobalOptions& global) {
  const auto start = std::chrono::steady_clock::now();
  const surfaces::MeshFormat format = surfaces::parse_mesh_format(request.format);
  const surfaces::MtlFlavour mtl_flavour = surfaces::parse_mtl_flavour(request.mtl);
  options.neighbourhood = settings.plane.neighbourhood;
  options.levels = settings.plane.levels;
  options.occurrence_weight = settings.plane.occurrence_weight;
  options.seed = settings.plane.seed;
  synthesis::check_surface_options(exemplar, options);
  surfaces::SurfaceMesh mesh = surfaces::import_mesh(request.mesh);
  const std::string stem =
      !request.name.empty() ? request.name : std::filesystem::path(request.mesh).stem().string();
  core::check_texture_set_name(stem);
  require_memory_limit(
      global, "texgen synth --mesh " + request.mesh + " --size " + std::to_string(request.size),
      request.size, "--size",
      [&](int size) { return synthesis::surface_run_peak_bytes(exemplar, mesh, options, size); });
  OutputFolder output(request.output);
  surfaces::TexturedMeshOptions bake_options;
  // Repair first, so the texture grows on the surface that is baked.
  surfaces::repair(mesh, bake_options.repair);

  tbb::task_arena arena(global.arena_threads());
  synthesis::SurfaceSynthesis synthesis;
  {
    core::Progress progress(
        "texgen synth " + exemplar.name + " on " + stem,
        static_cast<std::size_t>(synthesis::surface_passes(exemplar, mesh.mesh, options)),
        !global.quiet);
    arena.execute(
        [&] { synthesis = synthesis::synthesize_surface(exemplar, mesh.mesh, options, progress); });
  }
  for (const std::string& warning : synthesis.report.warnings) {
    std::cerr << "texgen synth: warning: " << warning << "\n";
  }
  const synthesis::SurfaceReport report = synthesis.report;
  nlohmann::json parameters = synthesis::settings_json(settings);
  parameters.update(request.files);
  parameters["seed"] = options.seed;
  parameters["texel_size"] = report.texel_size;
  parameters["vertex_spacing"] = options.vertex_spacing;
  parameters["surface_iterations"] = options.iterations;
  parameters["direction"] = surfaces::direction_guide_name(options.direction.guide);
  parameters["axis"] = {options.direction.axis.x, options.direction.axis.y,
                        options.direction.axis.z};
  parameters["symmetry"] = options.direction.symmetry;
  const std::unique_ptr<core::Field> field =
      synthesis::make_surface_field(exemplar, std::move(synthesis), settings.relief, parameters);

  bake_options.bake.size = request.size;
  bake_options.bake.name = stem;
  bake_options.atlas.map_size = request.size;
  surfaces::TexturedMesh textured;
  {
    core::Progress progress("texgen synth (bake)", static_cast<std::size_t>(request.size),
                            !global.quiet);
    textured =
        surfaces::texture_mesh(std::move(mesh), *field, bake_options, global.threads, progress);
  }
  nlohmann::json quality = report;
  quality.erase("seconds");
  nlohmann::json& manifest = textured.bake.set.manifest;
  record_run(manifest, options.seed, false, global);
  surfaces::record_mesh_file(manifest, format, stem, mtl_flavour);
  nlohmann::json synth;
  synth["exemplar_size"] = {exemplar.width(), exemplar.height_px()};
  synth["height_source"] = exemplar.has_height() ? "height map" : "luminance";
  synth["normal_source"] = exemplar.has_normal() ? "normal map" : "height";
  synth["surface"] = report;
  manifest["synthesis"] = synth;
  write_textured_mesh(textured, format, stem, mtl_flavour, request.write, request.output, global,
                      [&](core::StagedFiles& staged) {
                        const std::string report_file = stem + "_quality.json";
                        core::detail::write_text_file(quality.dump(2) + "\n",
                                                      staged.stage(report_file),
                                                      staged.final_path(report_file));
                      });
  output.keep();
  if (global.quiet) return;
  const synthesis::SurfaceLevelReport& finest = report.levels.front();
  std::cout << "synthesised " << exemplar.name << " over " << finest.vertices
            << " surface vertices (input " << report.input_vertices << ", " << report.levels.size()
            << " levels, texel " << report.texel_size << " object units, exemplar span "
            << report.exemplar_span << "; " << report.seconds << " s): match error "
            << finest.mean_match_error << ", coherent edges " << report.coherent_edges << ", "
            << report.direction.singular_faces << " singular faces\n";
  const std::filesystem::path prefix = std::filesystem::path(request.output) / stem;
  std::cout << "wrote " << prefix.string() << surfaces::mesh_format_extension(format) << " with "
            << prefix.string() << "_{basecolor,height,normal}.png, _displacement.exr, .json, "
            << "_quality.json ("
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
            << " s)\n";
}

}  // namespace texgen::cli
