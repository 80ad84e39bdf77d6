// `texgen preview SET_DIR -o FILE`: a texture set rendered on a mesh (or the built-in sphere
// or plane) with the Phong preview renderer; turntables and contact sheets.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "global_options.hpp"
#include "memory_limit.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/core/staged_files.hpp"
#include "texgen/core/text_file.hpp"
#include "texgen/core/texture_set_reader.hpp"
#include "texgen/surfaces/io/import.hpp"
#include "texgen/surfaces/preview/environment_file.hpp"
#include "texgen/surfaces/preview/memory.hpp"
#include "texgen/surfaces/preview/output.hpp"
#include "texgen/surfaces/preview/projection/choice.hpp"
#include "texgen/surfaces/preview/render.hpp"

namespace texgen::cli {

namespace {

namespace fs = std::filesystem;

/// What the command line asked for, as parsed by CLI11.
struct PreviewRequest {
  std::string set_dir;
  std::string name;
  std::string mesh = "sphere";
  std::string lights;
  std::string size = "512x512";
  int spp = 1;
  bool direct = false;         ///< alias of --projection direct
  std::string projection;      ///< uv|triplanar|direct; empty: per mesh (default_projection)
  double texture_scale = 0.0;  ///< texture units per object unit; 0 = from the set / mesh
  double triplanar_sharpness = 4.0;
  bool blinn = false;
  std::string normals = "bump";
  double bump_scale = 1.0;
  std::vector<double> ka, kd, ks;
  std::optional<double> shininess;
  std::string environment;
  std::optional<double> reflectivity;
  std::string aovs;
  int turntable = 0;
  bool sheet = false;
  double azimuth = 20.0;
  double elevation = 15.0;
  std::string output;
};

struct ImageSize {
  int width = 0, height = 0;
};

/// "W x H" or "N" (square), each 1..16384.
ImageSize parse_size(const std::string& text) {
  ImageSize size;
  char x = 0, extra = 0;
  std::istringstream in(text);
  const bool two =
      static_cast<bool>(in >> size.width >> x >> size.height) && (x == 'x' || x == 'X');
  if (!two) {
    std::istringstream square(text);
    if (!(square >> size.width) || (square >> extra)) size.width = 0;
    size.height = size.width;
  } else if (in >> extra) {
    size.width = 0;
  }
  if (size.width < 1 || size.height < 1 || size.width > 16384 || size.height > 16384) {
    throw core::Error("--size " + text, "must be WxH (or N) with each side 1..16384 pixels");
  }
  return size;
}

surfaces::PreviewAovs parse_aovs(const std::string& text) {
  surfaces::PreviewAovs aovs;
  std::istringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (item == "normal")
      aovs.normal = true;
    else if (item == "uv")
      aovs.uv = true;
    else if (item == "depth")
      aovs.depth = true;
    else if (item == "albedo")
      aovs.albedo = true;
    else if (item == "all")
      aovs = {true, true, true, true};
    else
      throw core::Error("--aov " + text,
                        "unknown AOV '" + item + "'; valid: normal, uv, depth, albedo, all");
  }
  return aovs;
}

glm::vec3 coefficient(const std::vector<double>& values, const char* flag) {
  if (values.size() != 1 && values.size() != 3) {
    throw core::Error(flag, "takes one number or three (r g b)");
  }
  for (const double v : values) {
    if (!(v >= 0.0) || !std::isfinite(v)) throw core::Error(flag, "coefficients must be >= 0");
  }
  return values.size() == 1
             ? glm::vec3(static_cast<float>(values[0]))
             : glm::vec3(static_cast<float>(values[0]), static_cast<float>(values[1]),
                         static_cast<float>(values[2]));
}

nlohmann::json read_manifest_only(const fs::path& manifest_path) {
  std::ifstream file(manifest_path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  const nlohmann::json manifest = nlohmann::json::parse(text.str(), nullptr, false);
  if (manifest.is_discarded() || !manifest.is_object()) {
    throw core::Error(manifest_path.string(), "the texture set manifest is not a JSON object");
  }
  return manifest;
}

/// `pixels_across`: the larger image dimension; the built-in sphere is tessellated for it.
surfaces::SurfaceMesh load_mesh(const std::string& mesh, int pixels_across) {
  if (mesh == "sphere") return surfaces::preview_sphere_mesh_for_view(pixels_across);
  if (mesh == "plane") return surfaces::preview_plane_mesh();
  return surfaces::import_mesh(mesh);
}

surfaces::NormalSource parse_normals(const std::string& text) {
  if (text == "bump") return surfaces::NormalSource::bump;
  if (text == "normal-map") return surfaces::NormalSource::normal_map;
  if (text == "none") return surfaces::NormalSource::geometric;
  throw core::Error("--normals " + text, "must be bump, normal-map or none");
}

fs::path numbered(const fs::path& path, int index) {
  char suffix[16];
  std::snprintf(suffix, sizeof suffix, "_%04d", index);
  return path.parent_path() / (path.stem().string() + suffix + path.extension().string());
}

/// One scene of the image (several side by side for --sheet), with how the set reaches it.
struct Shot {
  std::unique_ptr<surfaces::PreviewScene> scene;
  surfaces::Projection projection = surfaces::Projection::uv;
  std::unique_ptr<core::Field> field;  ///< direct projection
  surfaces::PreviewSurface surface;
};

/// --projection, or --direct (its alias); nullopt: the default for each mesh.
std::optional<surfaces::Projection> requested_projection(const PreviewRequest& request) {
  if (request.projection.empty()) {
    if (request.direct) return surfaces::Projection::direct;
    return std::nullopt;
  }
  const surfaces::Projection projection = surfaces::parse_projection(request.projection);
  if (request.direct && projection != surfaces::Projection::direct) {
    throw core::Error("--direct", "contradicts --projection " + request.projection +
                                      " (--direct means --projection direct)");
  }
  return projection;
}

void run_preview(const PreviewRequest& request, const GlobalOptions& global) {
  const auto start = std::chrono::steady_clock::now();
  // Everything is checked before any long work or output.
  if (request.output.empty())
    throw core::Error("texgen preview", "no output file; give -o FILE.png or FILE.exr");
  const fs::path output(request.output);
  surfaces::check_preview_path(output);
  core::require_writable_destination(output);
  core::recover_output_folder(output.has_parent_path() ? output.parent_path() : fs::path("."));
  const ImageSize size = parse_size(request.size);
  if (request.turntable < 0 || request.turntable > 3600) {
    throw core::Error("--turntable " + std::to_string(request.turntable), "must be 1..3600 frames");
  }
  if (request.turntable > 0 && request.sheet) {
    throw core::Error("--turntable", "cannot be combined with --sheet; render them separately");
  }
  if (!std::isfinite(request.bump_scale))
    throw core::Error("--bump-scale", "must be a finite number");

  const std::optional<surfaces::Projection> projection = requested_projection(request);
  const fs::path manifest_path = core::find_texture_set_manifest(request.set_dir, request.name);
  const nlohmann::json manifest = read_manifest_only(manifest_path);

  surfaces::PreviewSurface surface;
  surface.material = surfaces::material_from_manifest(manifest, manifest_path.string());
  if (!request.ka.empty()) surface.material.ka = coefficient(request.ka, "--ka");
  if (!request.kd.empty()) surface.material.kd = coefficient(request.kd, "--kd");
  if (!request.ks.empty()) surface.material.ks = coefficient(request.ks, "--ks");
  if (request.shininess) {
    if (!(*request.shininess >= 0.0 && *request.shininess <= 10000.0)) {
      throw core::Error("--shininess", "must be in [0, 10000]");
    }
    surface.material.shininess = *request.shininess;
  }
  if (request.reflectivity) {
    if (!(*request.reflectivity >= 0.0 && *request.reflectivity <= 1.0)) {
      throw core::Error("--reflectivity", "must be in [0, 1]");
    }
    surface.material.reflectivity = *request.reflectivity;
  }
  if (request.blinn) surface.material.model = surfaces::SpecularModel::blinn_phong;
  surface.normals = parse_normals(request.normals);
  surface.bump_scale = request.bump_scale;
  std::optional<surfaces::PreviewEnvironment> environment;
  if (!request.environment.empty()) {
    environment.emplace(surfaces::load_environment(request.environment));
    surface.environment = &*environment;
    if (!request.reflectivity && surface.material.reflectivity == 0.0)
      surface.material.reflectivity = 0.5;
  }
  std::optional<surfaces::LightRig> file_lights;
  if (!request.lights.empty()) file_lights = surfaces::load_light_rig(request.lights);

  surfaces::RenderSettings settings;
  settings.width = size.width;
  settings.height = size.height;
  settings.spp = request.spp;
  settings.threads = global.threads;
  settings.aovs = parse_aovs(request.aovs);
  const double aspect = static_cast<double>(size.width) / size.height;

  std::vector<std::string> meshes{request.mesh};
  if (request.sheet) {
    meshes = {"plane", "sphere"};
    if (request.mesh != "sphere" && request.mesh != "plane") meshes.push_back(request.mesh);
    settings.aovs = {};
  }
  std::vector<Shot> shots;
  bool need_maps = false;
  std::size_t triangles = 0;
  for (const std::string& name : meshes) {
    const surfaces::SurfaceMesh mesh = load_mesh(name, std::max(size.width, size.height));
    triangles += mesh.mesh.n_faces();
    const bool builtin = name == "sphere" || name == "plane";
    Shot shot;
    shot.scene = std::make_unique<surfaces::PreviewScene>(mesh);
    shot.projection = projection.value_or(surfaces::default_projection(manifest, mesh.has_uvs));
    surfaces::check_projection(shot.projection, manifest, mesh.has_uvs,
                               builtin ? name : mesh.source);
    // The frame `texgen mesh` recorded belongs to mesh files; the built-in shapes get their own.
    const surfaces::ObjectFrame frame =
        surfaces::projection_frame(manifest, mesh, !builtin, request.texture_scale);
    shot.surface = surface;
    if (shot.projection == surfaces::Projection::direct) {
      shot.field = surfaces::direct_field(manifest, frame);
      shot.surface.field = shot.field.get();
    } else if (shot.projection == surfaces::Projection::triplanar) {
      shot.surface.triplanar =
          surfaces::triplanar_mapping(manifest, frame, request.triplanar_sharpness);
    }
    need_maps = need_maps || shot.projection != surfaces::Projection::direct;
    shots.push_back(std::move(shot));
  }
  std::optional<core::TextureSet> set;
  std::optional<surfaces::PreviewMaps> maps;
  if (need_maps) {
    set.emplace(core::read_texture_set(manifest_path));
    maps.emplace(*set);
    for (Shot& shot : shots) {
      if (shot.projection != surfaces::Projection::direct) shot.surface.maps = &*maps;
    }
  }
  const int aov_count =
      settings.aovs.normal + settings.aovs.uv + settings.aovs.depth + settings.aovs.albedo;
  require_memory_limit(
      global, "texgen preview --size " + request.size, std::max(size.width, size.height), "--size",
      [&](int across) {
        const double scale = static_cast<double>(across) / std::max(size.width, size.height);
        return surfaces::preview_peak_bytes(
            std::max(1, static_cast<int>(size.width * scale)),
            std::max(1, static_cast<int>(size.height * scale)),
            std::max(1, request.turntable) * static_cast<int>(meshes.size()), aov_count,
            set ? static_cast<long double>(set->basecolor.spec().image_pixels()) : 0.0L, triangles);
      });

  const int frames = request.turntable > 0 ? request.turntable : 1;
  std::vector<surfaces::PreviewFrame> rendered;
  std::size_t tiles =
      surfaces::tile_count(settings) * shots.size() * static_cast<std::size_t>(frames);
  core::Progress progress("texgen preview", tiles, !global.quiet);
  for (int frame = 0; frame < frames; ++frame) {
    std::vector<surfaces::PreviewFrame> row;
    for (Shot& shot : shots) {
      const surfaces::PreviewScene& scene = *shot.scene;
      const double azimuth = request.azimuth + 360.0 * frame / frames;
      const surfaces::Camera camera = surfaces::frame_bounding_sphere(
          scene.bounding_center(), scene.bounding_radius(), aspect, azimuth, request.elevation);
      const surfaces::LightRig lights =
          file_lights ? *file_lights
                      : surfaces::studio_lights(scene.bounding_center(), scene.bounding_radius(),
                                                glm::normalize(camera.eye - camera.target));
      if (frame == 0) surfaces::check_lights_outside(scene, lights);
      row.push_back(
          surfaces::render_preview(scene, shot.surface, lights, camera, settings, progress));
    }
    rendered.push_back(row.size() == 1 ? std::move(row.front()) : surfaces::side_by_side(row));
  }

  const fs::path folder = output.has_parent_path() ? output.parent_path() : fs::path(".");
  core::StagedFiles staged(folder);
  std::vector<fs::path> written;
  std::size_t primary = 0, shadow = 0;
  for (std::size_t i = 0; i < rendered.size(); ++i) {
    const fs::path path = frames > 1 ? numbered(output, static_cast<int>(i)) : output;
    surfaces::stage_preview(rendered[i], path, staged);
    for (const fs::path& p : surfaces::preview_file_paths(path, rendered[i])) written.push_back(p);
    primary += rendered[i].stats.primary_rays;
    shadow += rendered[i].stats.shadow_rays;
  }
  staged.commit();
  if (!global.quiet) {
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::cout << "wrote " << written.front().string();
    if (written.size() > 1) std::cout << " and " << written.size() - 1 << " more file(s)";
    std::cout << " (" << rendered.front().color.spec().width << "x"
              << rendered.front().color.spec().height << " px, " << request.spp << " spp, "
              << primary << " primary + " << shadow << " shadow rays, " << static_cast<long>(ms)
              << " ms)\n";
  }
}

const char* kLightsHelp = R"(
Lights (--lights F.json; default: studio key, fill and rim with shadows):
  {"global_ambient": [r,g,b],
   "lights": [{"type": "point", "name": "key", "position": [x,y,z],
               "ambient": c, "diffuse": c, "specular": c, "kc": 1, "kl": 0, "kq": 0,
               "shadows": true}, ...]}
  types: ambient (ambient only), point, directional ("direction", no position or kc/kl/kq),
  spot (+ "direction", "cutoff" half-angle in degrees 0..90, "exponent" >= 0),
  area (+ "edge_u", "edge_v" rectangle edges, "samples" per edge 1..32: soft shadows).
  A colour c is a number or [r,g,b] (linear, >= 0). Unknown keys are errors. See docs/preview.md.
Phong per channel, clamped to [0,1]:
  I = ka*La(global) + sum att*spot*(ka*La + kd*Ld*max(n.l,0) + ks*Ls*max(r.v,0)^shininess)
  att = 1/(kc + kl*d + kq*d^2), spot = max(cos phi,0)^exponent inside the cone.
  ka and kd are multiplied by the basecolor; the material comes from the manifest's
  "material" object, then --ka/--kd/--ks/--shininess.
)";

}  // namespace

void register_preview(CLI::App& app, const GlobalOptions& global) {
  auto request = std::make_shared<PreviewRequest>();
  CLI::App* preview = app.add_subcommand(
      "preview", "Render a texture set on a mesh with the Phong preview renderer (PNG or EXR)");
  preview->add_option("set", request->set_dir, "Texture set folder (or its <name>.json manifest)")
      ->required()
      ->type_name("SET_DIR");
  preview
      ->add_option("-o,--output", request->output,
                   "Image to write: .png (8-bit sRGB) or .exr (32-bit linear); AOVs go to "
                   "<stem>_<aov>.exr (required)")
      ->type_name("FILE");
  preview->add_option("--name", request->name, "Which set when SET_DIR holds several")
      ->type_name("NAME");
  preview
      ->add_option("--mesh", request->mesh,
                   "Mesh file (.obj .off .ply .stl .gltf .glb; without uvs it is shown by "
                   "--projection triplanar or direct), or the built-in sphere or plane")
      ->type_name("FILE|sphere|plane")
      ->capture_default_str();
  preview->add_option("--lights", request->lights, "Light file (JSON, see below)")
      ->type_name("F.json");
  preview->add_option("--size", request->size, "Image size WxH (or N), 1..16384 each")
      ->type_name("WxH")
      ->capture_default_str();
  preview->add_option("--spp", request->spp, "Samples per pixel, stratified, 1..4096")
      ->type_name("N")
      ->check(CLI::Range(1, 4096))
      ->capture_default_str();
  preview
      ->add_option("--projection", request->projection,
                   "How the set reaches the mesh: uv (its uvs), triplanar (maps projected along "
                   "x, y, z, blended by the normal), direct (the solid texture evaluated at each "
                   "visible point). Default: uv when the mesh has uvs, else direct for a solid "
                   "texture, else triplanar")
      ->type_name("uv|triplanar|direct");
  preview->add_flag("--direct", request->direct, "Same as --projection direct");
  preview
      ->add_option("--texture-scale", request->texture_scale,
                   "Triplanar and direct: texture units per object unit (one tile = the set's "
                   "extent); default: the mesh's largest extent = 1, or the object_frame "
                   "`texgen mesh` recorded")
      ->type_name("S");
  preview
      ->add_option("--triplanar-sharpness", request->triplanar_sharpness,
                   "Triplanar blend exponent k (weights |n_axis|^k), 1..64; larger = narrower "
                   "blend zones")
      ->type_name("K")
      ->capture_default_str();
  preview->add_flag("--blinn", request->blinn,
                    "Blinn-Phong specular (n.h)^a instead of Phong (r.v)^a");
  preview
      ->add_option("--normals", request->normals,
                   "Shading normals: bump (height map, Blinn 1978), normal-map, none")
      ->type_name("KIND")
      ->capture_default_str();
  preview->add_option("--bump-scale", request->bump_scale, "Multiplies the height for bump mapping")
      ->type_name("S")
      ->capture_default_str();
  preview->add_option("--ka", request->ka, "Ambient coefficient: k or r g b (default 1)")
      ->expected(1, 3)
      ->type_name("K");
  preview->add_option("--kd", request->kd, "Diffuse coefficient: k or r g b (default 1)")
      ->expected(1, 3)
      ->type_name("K");
  preview->add_option("--ks", request->ks, "Specular coefficient: k or r g b (default 0.2)")
      ->expected(1, 3)
      ->type_name("K");
  preview->add_option("--shininess", request->shininess, "Phong exponent, 0..10000 (default 32)")
      ->type_name("A");
  preview
      ->add_option("--env", request->environment,
                   "Lat-long environment map: background and reflections (8-bit = sRGB, "
                   "float = linear)")
      ->type_name("FILE");
  preview
      ->add_option("--reflectivity", request->reflectivity,
                   "Environment reflection weight 0..1 (times ks; default 0.5 with --env)")
      ->type_name("R");
  preview->add_option("--aov", request->aovs, "Extra EXR images: normal,uv,depth,albedo or all")
      ->type_name("LIST");
  preview
      ->add_option("--turntable", request->turntable,
                   "Render N frames around the object: <stem>_0000.png ...")
      ->type_name("N");
  preview->add_flag("--sheet", request->sheet,
                    "Contact sheet: the set on a plane, a sphere and the --mesh, side by side");
  preview->add_option("--azimuth", request->azimuth, "Camera azimuth around +y, degrees")
      ->type_name("DEG")
      ->capture_default_str();
  preview->add_option("--elevation", request->elevation, "Camera elevation, degrees (-89..89)")
      ->type_name("DEG")
      ->check(CLI::Range(-89.0, 89.0))
      ->capture_default_str();
  preview->footer(kLightsHelp);
  preview->callback([request, &global] { run_preview(*request, global); });
}

}  // namespace texgen::cli
