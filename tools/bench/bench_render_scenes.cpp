// The scenes of `texgen bench render`: the textured bench mesh and the comparison sphere.

#include "bench_render_scenes.hpp"

#include <filesystem>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "texgen/core/error.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/core/scaled_field.hpp"
#include "texgen/procedural/solid.hpp"
#include "texgen/surfaces/io/import.hpp"
#include "texgen/surfaces/texturing/textured_mesh.hpp"

namespace texgen::bench {

surfaces::SurfaceMesh load_bench_mesh(const std::string& path) {
  if (path == "sphere") return surfaces::preview_sphere_mesh();
  if (!std::filesystem::exists(path)) {
    throw core::Error(path,
                      "no such mesh; give --mesh FILE or --mesh sphere (the default is the "
                      "Stanford bunny of ../shared/data, run from the checkout)");
  }
  return surfaces::import_mesh(path);
}

TexturedBenchScene make_textured_bench_scene(surfaces::SurfaceMesh mesh, int map_size) {
  TexturedBenchScene out;
  const surfaces::ObjectFrame frame = surfaces::unit_object_frame(mesh);
  out.field = std::make_shared<core::ScaledField>(
      procedural::make_solid("marble", nlohmann::json::object(), {}), frame.origin, frame.scale);
  surfaces::TexturedMeshOptions options;
  options.bake.size = map_size;
  options.bake.name = "marble";
  surfaces::TexturedMesh textured = surfaces::texture_mesh(std::move(mesh), *out.field, options,
                                                           kBenchThreads, core::Progress::silent());
  out.atlas_seconds = textured.atlas_seconds;
  out.bake_seconds = textured.bake_seconds;
  out.map_size = map_size;
  out.maps = std::make_unique<surfaces::PreviewMaps>(textured.bake.set);
  out.mesh = std::move(textured.mesh);
  out.scene = std::make_unique<surfaces::PreviewScene>(out.mesh);
  out.camera = surfaces::frame_bounding_sphere(out.scene->bounding_center(),
                                               out.scene->bounding_radius(), 1.0);
  out.lights = surfaces::studio_lights(out.scene->bounding_center(), out.scene->bounding_radius(),
                                       glm::normalize(out.camera.eye - out.camera.target));
  return out;
}

ComparisonScene comparison_scene(int size) {
  ComparisonScene out;
  out.size = size;
  // The analytic sphere's own bounds (the mesh's bounding box would give sqrt(3)).
  out.camera = surfaces::frame_bounding_sphere(glm::dvec3(0.0), 1.0, 1.0, 20.0, 15.0, 0.9);
  out.light.name = "key";
  out.light.kind = surfaces::LightKind::point;
  out.light.position = glm::dvec3(-3.0, 4.0, 5.0);
  out.light.diffuse = glm::vec3(1.0f);
  out.light.specular = glm::vec3(1.0f);
  out.light.shadows = true;
  out.material.ka = glm::vec3(1.0f);
  out.material.kd = glm::vec3(1.0f);
  out.material.ks = glm::vec3(0.5f);
  out.material.shininess = 40.0;
  out.material.model = surfaces::SpecularModel::phong;
  return out;
}

}  // namespace texgen::bench
