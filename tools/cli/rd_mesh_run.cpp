#include "rd_mesh_run.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>

#include "memory_limit.hpp"
#include "output_folder.hpp"
#include "run_manifest.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/core/staged_files.hpp"
#include "texgen/surfaces/io/import.hpp"
#include "texgen/surfaces/reaction_diffusion/memory.hpp"
#include "texgen/surfaces/reaction_diffusion/mesh.hpp"
#include "texgen/surfaces/texturing/textured_mesh.hpp"

namespace texgen::cli {

void run_rd_on_mesh(const RdMeshRequest& request, const surfaces::rd::System& system,
                    const GlobalOptions& global) {
  const surfaces::MeshFormat format = surfaces::parse_mesh_format(request.format);
  const surfaces::MtlFlavour mtl_flavour = surfaces::parse_mtl_flavour(request.mtl);
  surfaces::SurfaceMesh mesh = surfaces::import_mesh(request.mesh);
  const std::string stem =
      !request.name.empty() ? request.name : std::filesystem::path(request.mesh).stem().string();
  core::check_texture_set_name(stem);
  require_memory_limit(global,
                       "texgen rd " + system.name + " --mesh " + request.mesh + " --size " +
                           std::to_string(request.size),
                       request.size, "--size", [&](int size) {
                         return surfaces::rd::mesh_run_peak_bytes(mesh, system, size);
                       });
  OutputFolder output(request.output);
  const auto start = std::chrono::steady_clock::now();
  surfaces::TexturedMeshOptions options;
  // Repair first, so the pattern grows on the surface that is baked.
  surfaces::repair(mesh, options.repair);
  surfaces::rd::MeshPattern grown;
  {
    core::Progress progress("texgen rd " + system.name + " (grow)", system.cascade ? 2000 : 1000,
                            !global.quiet);
    grown = surfaces::rd::grow_on_mesh(mesh, system, global.threads, progress);
  }
  const surfaces::ObjectFrame frame = surfaces::unit_object_frame(mesh);
  const std::unique_ptr<core::Field> field =
      surfaces::rd::make_mesh_field(grown, system, 1.0 / frame.scale);
  options.bake.size = request.size;
  options.bake.name = stem;
  options.atlas.map_size = request.size;
  core::Progress progress("texgen rd " + system.name + " (bake)",
                          static_cast<std::size_t>(request.size), !global.quiet);
  surfaces::TexturedMesh textured =
      surfaces::texture_mesh(std::move(mesh), *field, options, global.threads, progress);
  nlohmann::json& manifest = textured.bake.set.manifest;
  record_run(manifest, system.seed, false, global);
  surfaces::record_mesh_file(manifest, format, stem, mtl_flavour);
  nlohmann::json rd = grown.to_json();
  rd["system"] = system.name;
  manifest["reaction_diffusion"] = rd;
  write_textured_mesh(textured, format, stem, mtl_flavour, request.write, request.output, global);
  output.keep();
  if (global.quiet) return;
  const surfaces::rd::StepReport& last = grown.pattern.stages.back();
  std::cout << "grew " << system.name << " on " << grown.remesh.output_vertices
            << " simulation vertices (input " << grown.remesh.input_vertices << "; wavelength "
            << grown.pattern.wavelength / grown.pattern_per_object
            << " object units): " << last.steps << " " << last.scheme << " steps, "
            << (last.steady ? "steady" : "NOT steady") << " (residual " << last.residual << ")\n";
  const std::filesystem::path prefix = std::filesystem::path(request.output) / stem;
  std::cout << "wrote " << prefix.string() << surfaces::mesh_format_extension(format) << " with "
            << prefix.string() << "_{basecolor,height,normal}.png, _displacement.exr, .json ("
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
            << " s)\n";
}

}  // namespace texgen::cli
