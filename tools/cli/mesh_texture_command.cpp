#include "mesh_texture_command.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "memory_limit.hpp"
#include "mtl_option.hpp"
#include "output_folder.hpp"
#include "run_manifest.hpp"
#include "solid_field_options.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/core/scaled_field.hpp"
#include "texgen/core/staged_files.hpp"
#include "texgen/core/texture_set.hpp"
#include "texgen/surfaces/io/import.hpp"
#include "texgen/surfaces/mesh/generators.hpp"
#include "texgen/surfaces/texturing/textured_mesh.hpp"
#include "write_options.hpp"

namespace texgen::cli {

namespace {

constexpr int kMaxSize = 16384;

struct MeshTextureRequest {
  std::string file;  ///< empty = the built-in torus
  std::string texture = "solid:marble";
  SolidFieldRequest field;
  int size = 1024;
  double texels_per_unit = 0.0;
  double texture_scale = 0.0;
  bool reuv = false;
  bool displace = false;
  double target_edge = 0.0;
  std::string format = "obj";
  std::string mtl = "blender";
  core::TextureSetWriteOptions write;
  std::string output;
  std::string name;
};

/// "solid:marble" -> "marble"; other generators are refused with the valid form.
std::string solid_pattern(const std::string& texture) {
  const std::string prefix = "solid:";
  if (texture.rfind(prefix, 0) != 0 || texture.size() == prefix.size()) {
    const std::string kind = texture.substr(0, texture.find(':'));
    throw core::Error("--texture " + texture,
                      "unknown generator '" + kind +
                          "'; give solid:PATTERN (e.g. solid:marble, see texgen solid --list)");
  }
  return texture.substr(prefix.size());
}

std::string fixed(double value, int digits) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(digits);
  out << value;
  return out.str();
}

surfaces::SurfaceMesh load_mesh(const MeshTextureRequest& request) {
  if (!request.file.empty()) {
    return surfaces::import_mesh(request.file);
  }
  surfaces::SurfaceMesh torus = surfaces::build_surface_mesh(surfaces::make_torus(96, 48));
  torus.source = "built-in torus";
  torus.has_uvs = false;  // show the atlas, not the torus' stretched lat-long uvs
  return torus;
}

void run_mesh_texture(const MeshTextureRequest& request, const GlobalOptions& global) {
  if (request.output.empty()) {
    throw core::Error("texgen mesh", "no output folder; give -o DIR");
  }
  core::check_write_options(request.write);
  if (request.texture_scale < 0.0 || !std::isfinite(request.texture_scale)) {
    throw core::Error("--texture-scale " + std::to_string(request.texture_scale),
                      "must be > 0 texture units per object unit (0 = fit the mesh)");
  }
  const surfaces::MeshFormat format = surfaces::parse_mesh_format(request.format);
  const surfaces::MtlFlavour mtl_flavour = surfaces::parse_mtl_flavour(request.mtl);
  SolidFieldRequest field_request = request.field;
  field_request.pattern = solid_pattern(request.texture);
  SolidFieldChoice choice = resolve_solid_field(field_request, 0.0, "texgen mesh");

  surfaces::SurfaceMesh mesh = load_mesh(request);
  const std::size_t triangles = mesh.mesh.n_faces();
  const std::size_t max_triangles = surfaces::DisplaceOptions{}.max_triangles;
  require_memory_limit(global,
                       "texgen mesh --size " + std::to_string(request.size) +
                           (request.displace ? " --displace" : ""),
                       request.size, "--size", [&](int size) {
                         return surfaces::textured_mesh_peak_bytes(size, triangles,
                                                                   request.displace, max_triangles);
                       });
  const std::string stem = !request.name.empty() ? request.name
                           : request.file.empty()
                               ? std::string("torus")
                               : std::filesystem::path(request.file).stem().string();
  core::check_texture_set_name(stem);
  surfaces::ObjectFrame frame = surfaces::unit_object_frame(mesh);
  if (request.texture_scale > 0.0) frame.scale = request.texture_scale;
  const core::ScaledField field(std::move(choice.field), frame.origin, frame.scale);

  surfaces::TexturedMeshOptions options;
  options.bake.size = request.size;
  options.bake.name = stem;
  options.atlas.map_size = request.size;
  options.atlas.texels_per_unit = request.texels_per_unit;
  options.reuv = request.reuv;
  options.displace = request.displace;
  options.displacement.target_edge_length = request.target_edge;

  OutputFolder output(request.output);
  const auto start = std::chrono::steady_clock::now();
  core::Progress progress("texgen mesh " + stem, static_cast<std::size_t>(request.size),
                          !global.quiet);
  surfaces::TexturedMesh textured =
      surfaces::texture_mesh(std::move(mesh), field, options, global.threads, progress);
  nlohmann::json& manifest = textured.bake.set.manifest;
  record_run(manifest, choice.seed, false, global);
  manifest["object_frame"] = field.frame();
  surfaces::record_mesh_file(manifest, format, stem, mtl_flavour);
  manifest["timings_ms"]["setup"] = choice.setup_ms;
  if (choice.preset) manifest["preset"] = request.field.preset;

  write_textured_mesh(textured, format, stem, mtl_flavour, request.write, request.output, global);
  output.keep();
  if (global.quiet) return;
  if (textured.atlas) {
    const surfaces::AtlasReport& a = *textured.atlas;
    std::cout << "atlas: " << a.charts << " charts, " << a.flipped_triangles
              << " flipped, L2 stretch " << fixed(a.l2_stretch, 3) << ", packing "
              << fixed(a.packing_efficiency, 3) << " (" << fixed(textured.atlas_seconds, 2)
              << " s)\n";
  }
  std::cout << "baked " << request.size << "x" << request.size << " " << request.texture << " ("
            << fixed(textured.bake_seconds, 2) << " s)\n";
  if (textured.displacement) {
    std::cout << "displaced: " << textured.displacement->reason << "\n";
  }
  const std::filesystem::path prefix = std::filesystem::path(request.output) / stem;
  std::cout << "wrote " << prefix.string() << surfaces::mesh_format_extension(format) << " with "
            << prefix.string() << "_{basecolor,height,normal}.png, _displacement.exr, .json ("
            << fixed(
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                   2)
            << " s)\n";
}

}  // namespace

void register_mesh_texture(CLI::App& mesh, const GlobalOptions& global) {
  auto request = std::make_shared<MeshTextureRequest>();
  mesh.add_option("file", request->file,
                  "Mesh file (.obj .off .ply .stl .gltf .glb); default: a built-in torus")
      ->type_name("FILE");
  mesh.add_option("--texture", request->texture,
                  "What to bake: solid:PATTERN (see texgen solid --list)")
      ->type_name("GEN:NAME")
      ->capture_default_str();
  add_solid_field_options(mesh, request->field);
  mesh.add_option("-o,--output", request->output,
                  "Output folder for the mesh, its material and the texture set (required)")
      ->type_name("DIR");
  mesh.add_option("--name", request->name, "File name stem (default: the mesh file's stem)")
      ->type_name("NAME");
  mesh.add_option("--size", request->size, "Map edge in texels, 1..16384")
      ->type_name("N")
      ->check(CLI::Range(1, kMaxSize))
      ->capture_default_str();
  mesh.add_option("--texels-per-unit", request->texels_per_unit,
                  "Fixed atlas density in texels per object unit (default: as dense as the "
                  "map allows)")
      ->type_name("T")
      ->check(CLI::NonNegativeNumber);
  mesh.add_option("--texture-scale", request->texture_scale,
                  "Texture units per object unit (default: the mesh's largest extent spans one "
                  "unit tile)")
      ->type_name("S");
  mesh.add_flag("--reuv", request->reuv, "Build a new UV atlas even when the mesh has uvs");
  mesh.add_flag("--displace", request->displace,
                "Also tessellate adaptively and move vertices by the displacement map");
  mesh.add_option("--target-edge", request->target_edge,
                  "With --displace: never split edges shorter than this (object units; "
                  "default one map texel on the surface)")
      ->type_name("L")
      ->check(CLI::NonNegativeNumber);
  mesh.add_option("--format", request->format, "Output format: obj (with mtl), gltf, ply")
      ->type_name("FMT")
      ->capture_default_str();
  add_mtl_option(mesh, request->mtl);
  add_write_options(mesh, request->write);
  mesh.callback([request, &mesh, &global] {
    if (mesh.get_subcommands().empty()) run_mesh_texture(*request, global);
  });
}

}  // namespace texgen::cli
