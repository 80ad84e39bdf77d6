#pragma once
/// \file
/// The scenes of `texgen bench render`: a textured mesh (the Stanford bunny by default) with
/// atlas-baked marble maps and the studio lights, and the small "comparison sphere" scene
/// that is rendered by both texgen and POV-Ray.

#include <memory>
#include <string>

#include <glm/vec3.hpp>

#include "texgen/core/field.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"
#include "texgen/surfaces/preview/camera.hpp"
#include "texgen/surfaces/preview/lights.hpp"
#include "texgen/surfaces/preview/maps.hpp"
#include "texgen/surfaces/preview/material.hpp"
#include "texgen/surfaces/preview/scene.hpp"

namespace texgen::bench {

/// Worker threads of every 2-thread figure (the issue fixes them; the machine has 2 cores).
inline constexpr int kBenchThreads = 2;

/// `path` read (texture_mesh repairs it later), or the built-in preview sphere for "sphere". Throws
/// core::Error (one line: the path and how to give another) when the file does not exist.
surfaces::SurfaceMesh load_bench_mesh(const std::string& path);

/// A mesh ready to render: uvs (a new atlas when it had none), marble maps baked into them,
/// the BVH, a square-frame camera and the studio lights.
struct TexturedBenchScene {
  surfaces::SurfaceMesh mesh;                ///< with uvs
  std::shared_ptr<const core::Field> field;  ///< marble scaled to the mesh (unit frame)
  std::unique_ptr<surfaces::PreviewScene> scene;
  std::unique_ptr<surfaces::PreviewMaps> maps;  ///< the baked set as MIP pyramids
  surfaces::Camera camera;                      ///< frames the bounding sphere, aspect 1
  surfaces::LightRig lights;                    ///< studio_lights(): key, fill, rim, shadowed
  int map_size = 0;                             ///< texels per side of the baked maps
  double atlas_seconds = 0.0;                   ///< uv atlas build (0 when the mesh had uvs)
  double bake_seconds = 0.0;                    ///< atlas bake of the marble maps
};

/// Atlases (if needed) and bakes `mesh` into `map_size`^2 marble maps (default marble
/// parameters, seed 0, in the mesh's unit object frame) with kBenchThreads workers.
TexturedBenchScene make_textured_bench_scene(surfaces::SurfaceMesh mesh, int map_size);

/// The scene texgen and POV-Ray both render: a unit sphere at the origin with a marble
/// pigment, Phong highlight (ks 0.5, exponent 40), one shadowed white point light, a small
/// global ambient, square frame, no bump (POV-Ray's sphere has none).
struct ComparisonScene {
  int size = 512;  ///< frame edge in pixels
  surfaces::Camera camera;
  surfaces::Light light;  ///< point light, diffuse = specular = 1, no attenuation
  glm::vec3 global_ambient{0.04f};
  surfaces::Material material;
  glm::vec3 background{0.02f};
};

/// The comparison scene for a `size` x `size` frame.
ComparisonScene comparison_scene(int size);

}  // namespace texgen::bench
