// Triplanar projection: the built-in plane seen head-on looks exactly as through its uvs,
// a sphere shows no seams where the projections hand over, and bump and normal maps are
// turned into the surface's frame (a flat map leaves the shading normal unchanged).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render_test_support.hpp"
#include "texgen/core/error.hpp"
#include "texgen/surfaces/preview/projection/choice.hpp"
#include "texgen/surfaces/preview/render.hpp"

namespace texgen::surfaces {
namespace {

using testing::pixel;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Smooth colour and a bumpy height (amplitude 0.05 object units) whose normal map is the
/// height's own slope at `tiles_per_unit` (so bump and normal map describe one surface).
core::TextureSet wavy_set(int size, double tiles_per_unit) {
  const double a = 0.05;
  return testing::make_set(
      size,
      [](double u, double v) {
        return glm::dvec3(0.5 + 0.4 * std::sin(kTwoPi * u), 0.5 + 0.4 * std::sin(kTwoPi * v),
                          0.5 + 0.3 * std::cos(kTwoPi * (u + v)));
      },
      [a](double u, double v) { return a * std::sin(kTwoPi * u) * std::cos(kTwoPi * v); },
      [a, tiles_per_unit](double u, double v) {
        const double du = a * kTwoPi * std::cos(kTwoPi * u) * std::cos(kTwoPi * v);
        const double dv = -a * kTwoPi * std::sin(kTwoPi * u) * std::sin(kTwoPi * v);
        return glm::normalize(glm::dvec3(-du * tiles_per_unit, -dv * tiles_per_unit, 1.0));
      });
}

/// The set's tile placed on `mesh` as the preview command places it (extent 1).
TriplanarMapping mapping_for(const SurfaceMesh& mesh, double sharpness = 4.0) {
  const nlohmann::json manifest = {{"generator", "synthesis:image"}, {"extent", 1.0}};
  return triplanar_mapping(manifest, projection_frame(manifest, mesh, false, 0.0), sharpness);
}

double max_difference(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b) {
  const std::vector<float> va = testing::image_values(a), vb = testing::image_values(b);
  double worst = 0.0;
  for (std::size_t i = 0; i < va.size(); ++i) {
    worst = std::max(worst, std::abs(static_cast<double>(va[i]) - static_cast<double>(vb[i])));
  }
  return worst;
}

TEST(Triplanar, PlaneSeenHeadOnEqualsItsUvMapping) {
  const SurfaceMesh plane = preview_plane_mesh();
  const TriplanarMapping mapping = mapping_for(plane);
  EXPECT_DOUBLE_EQ(mapping.tiles_per_unit, 0.5) << "the plane spans one tile";
  const core::TextureSet set = wavy_set(64, mapping.tiles_per_unit);
  const PreviewMaps maps(set);
  const PreviewScene scene(plane);
  RenderSettings settings;
  settings.width = settings.height = 64;
  settings.aovs.albedo = settings.aovs.normal = true;
  const Camera camera = testing::top_camera(3.0, 40.0);
  const LightRig rig = studio_lights({0, 0, 0}, 1.5, {0, 0, 1});
  for (const NormalSource normals :
       {NormalSource::bump, NormalSource::normal_map, NormalSource::geometric}) {
    PreviewSurface uv;
    uv.maps = &maps;
    uv.normals = normals;
    PreviewSurface triplanar = uv;
    triplanar.triplanar = mapping;
    const PreviewFrame a = render_preview(scene, uv, rig, camera, settings);
    const PreviewFrame b = render_preview(scene, triplanar, rig, camera, settings);
    // Same texels, same MIP level; only the uv's rounding differs (barycentric vs projected).
    EXPECT_LT(max_difference(a.albedo, b.albedo), 1e-5) << static_cast<int>(normals);
    EXPECT_LT(max_difference(a.normal, b.normal), 1e-5) << static_cast<int>(normals);
    EXPECT_LT(max_difference(a.color, b.color), 1e-5) << static_cast<int>(normals);
  }
}

/// Largest per-pixel albedo step (any channel, to the right or below) among pixels whose
/// triplanar weights put them in blend zones, and among pixels inside one projection;
/// pixels near the silhouette (n.v < 0.4) are left out, where any texture compresses.
struct Steps {
  double blend = 0.0, interior = 0.0;
  int blend_pixels = 0, interior_pixels = 0;
};
Steps albedo_steps(const PreviewFrame& frame, const Camera& camera, double sharpness) {
  Steps steps;
  const int w = frame.albedo.spec().width, h = frame.albedo.spec().height;
  for (int y = 0; y + 1 < h; ++y) {
    for (int x = 0; x + 1 < w; ++x) {
      const glm::dvec3 n = pixel(frame.normal, x, y);
      if (glm::length(n) < 0.5 || glm::length(pixel(frame.normal, x + 1, y)) < 0.5 ||
          glm::length(pixel(frame.normal, x, y + 1)) < 0.5)
        continue;
      const glm::dvec3 view = -testing::pixel_ray(camera, w, h, x, y).direction;
      if (glm::dot(n, view) < 0.4) continue;
      glm::dvec3 weight(std::pow(std::abs(n.x), sharpness), std::pow(std::abs(n.y), sharpness),
                        std::pow(std::abs(n.z), sharpness));
      weight /= weight.x + weight.y + weight.z;
      const double largest = std::max({weight.x, weight.y, weight.z});
      const double second =
          weight.x + weight.y + weight.z - largest - std::min({weight.x, weight.y, weight.z});
      const glm::dvec3 c = pixel(frame.albedo, x, y);
      const glm::dvec3 dx = glm::abs(pixel(frame.albedo, x + 1, y) - c);
      const glm::dvec3 dy = glm::abs(pixel(frame.albedo, x, y + 1) - c);
      const double step = std::max({dx.x, dx.y, dx.z, dy.x, dy.y, dy.z});
      if (second > 0.1) {
        steps.blend = std::max(steps.blend, step);
        ++steps.blend_pixels;
      } else if (largest > 0.99) {
        steps.interior = std::max(steps.interior, step);
        ++steps.interior_pixels;
      }
    }
  }
  return steps;
}

TEST(Triplanar, ARegionCropKeepsTheWholeImagesTexelScale) {
  const SurfaceMesh plane = preview_plane_mesh();
  const nlohmann::json whole = {{"generator", "solid:marble"}, {"extent", 2.0}, {"size", 64}};
  nlohmann::json crop = whole;
  crop["region"] = {{"x", 16}, {"y", 8}, {"width", 32}, {"height", 16}};
  const ObjectFrame frame = projection_frame(whole, plane, false, 0.0);
  const TriplanarMapping a = triplanar_mapping(whole, frame, 4.0);
  const TriplanarMapping b = triplanar_mapping(crop, frame, 4.0);
  // Half the width: twice the tiles per unit along u; half as tall again along v.
  EXPECT_DOUBLE_EQ(b.tiles_per_unit, 2.0 * a.tiles_per_unit);
  EXPECT_DOUBLE_EQ(a.aspect, 1.0);
  EXPECT_DOUBLE_EQ(b.aspect, 0.5);
  // Head-on, a texel of the crop covers as much of the plane as a texel of the whole image:
  // 1 / (tiles_per_unit * 32) along u and aspect / (tiles_per_unit * 16) along v.
  const double whole_texel = 1.0 / (a.tiles_per_unit * 64.0);
  EXPECT_DOUBLE_EQ(1.0 / (b.tiles_per_unit * 32.0), whole_texel);
  EXPECT_DOUBLE_EQ(b.aspect / (b.tiles_per_unit * 16.0), whole_texel);
}

TEST(Triplanar, SphereShowsNoSeamsInTheBlendZones) {
  const SurfaceMesh sphere = preview_sphere_mesh_for_view(160);
  const TriplanarMapping mapping = mapping_for(sphere);
  const core::TextureSet set = wavy_set(128, mapping.tiles_per_unit);
  const PreviewMaps maps(set);
  const PreviewScene scene(sphere);
  RenderSettings settings;
  settings.width = settings.height = 160;
  settings.aovs.albedo = settings.aovs.normal = true;
  const Camera camera =
      frame_bounding_sphere(scene.bounding_center(), scene.bounding_radius(), 1.0, 30.0, 35.0);
  PreviewSurface surface;
  surface.maps = &maps;
  surface.normals = NormalSource::geometric;
  surface.triplanar = mapping;
  const PreviewFrame frame = render_preview(scene, surface, {}, camera, settings);
  const Steps steps = albedo_steps(frame, camera, mapping.sharpness);
  ASSERT_GT(steps.blend_pixels, 500);
  ASSERT_GT(steps.interior_pixels, 500);
  // Tolerance: a pixel step in a blend zone at most 1.5x the largest inside one projection.
  // A seam (the projections switched instead of blended) steps by up to the full colour
  // contrast, 0.8, where this texture's smooth waves step by ~0.03 per pixel.
  EXPECT_LE(steps.blend, 1.5 * steps.interior)
      << "blend zones step by " << steps.blend << " per pixel, interiors by " << steps.interior;
}

TEST(Triplanar, FlatMapsLeaveTheNormalAndBumpAgreesWithTheNormalMap) {
  const SurfaceMesh sphere = preview_sphere_mesh_for_view(96);
  const PreviewScene scene(sphere);
  const TriplanarMapping mapping = mapping_for(sphere);
  RenderSettings settings;
  settings.width = settings.height = 96;
  settings.aovs.normal = true;
  const Camera camera =
      frame_bounding_sphere(scene.bounding_center(), scene.bounding_radius(), 1.0, 30.0, 35.0);
  const LightRig rig = studio_lights(scene.bounding_center(), scene.bounding_radius(),
                                     glm::normalize(camera.eye - camera.target));
  const auto render = [&](const PreviewMaps& maps, NormalSource normals) {
    PreviewSurface surface;
    surface.maps = &maps;
    surface.normals = normals;
    surface.triplanar = mapping;
    return render_preview(scene, surface, rig, camera, settings);
  };
  // A flat-height set (normal map +Z): bump, normal map and no mapping shade alike, exactly
  // up to rounding. (Blending the projections' own normals instead would tilt the sphere's
  // normals towards the axes in the blend zones.)
  const core::TextureSet flat = testing::flat_set(32);
  const PreviewMaps flat_maps(flat);
  const PreviewFrame geometric = render(flat_maps, NormalSource::geometric);
  const PreviewFrame bump = render(flat_maps, NormalSource::bump);
  const PreviewFrame normal_map = render(flat_maps, NormalSource::normal_map);
  EXPECT_LT(max_difference(geometric.color, bump.color), 1e-6);
  EXPECT_LT(max_difference(geometric.color, normal_map.color), 1e-6);
  EXPECT_LT(max_difference(geometric.normal, bump.normal), 1e-6);
  EXPECT_LT(max_difference(geometric.normal, normal_map.normal), 1e-6);

  // A wavy height with its own slope as the normal map: the two give the same lighting up
  // to the bump's finite differences and the normal map's texel interpolation.
  const core::TextureSet wavy = wavy_set(256, mapping.tiles_per_unit);
  const PreviewMaps wavy_maps(wavy);
  const PreviewFrame from_height = render(wavy_maps, NormalSource::bump);
  const PreviewFrame from_normals = render(wavy_maps, NormalSource::normal_map);
  double worst_angle = 0.0, tilt = 0.0;
  for (int y = 0; y < settings.height; ++y) {
    for (int x = 0; x < settings.width; ++x) {
      const glm::dvec3 a = pixel(from_height.normal, x, y), b = pixel(from_normals.normal, x, y);
      const glm::dvec3 g = pixel(geometric.normal, x, y);
      if (glm::length(g) < 0.5) continue;
      worst_angle = std::max(worst_angle, std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)));
      tilt = std::max(tilt, std::acos(std::clamp(glm::dot(a, g), -1.0, 1.0)));
    }
  }
  EXPECT_GT(tilt, 0.1) << "the wavy height tilts the normals";
  EXPECT_LT(worst_angle, 0.2 * tilt) << "bump and normal map disagree";
}

TEST(Triplanar, MeshesWithoutUvsNeedTriplanarForMaps) {
  RawMesh raw;
  raw.add_vertex({-1, -1, 0});
  raw.add_vertex({1, -1, 0});
  raw.add_vertex({0, 1, 0});
  raw.add_face({0, 1, 2});
  const SurfaceMesh mesh = build_surface_mesh(raw);
  const PreviewScene scene(mesh);
  ASSERT_FALSE(scene.has_uvs());
  const core::TextureSet set = testing::flat_set();
  const PreviewMaps maps(set);
  PreviewSurface surface;
  surface.maps = &maps;
  surface.triplanar = mapping_for(mesh);
  RenderSettings settings;
  settings.width = settings.height = 16;
  EXPECT_NO_THROW(render_preview(scene, surface, {}, testing::top_camera(), settings));
  surface.triplanar->sharpness = 0.5;
  EXPECT_THROW(render_preview(scene, surface, {}, testing::top_camera(), settings), core::Error);
}

TEST(Projection, DefaultsAndRefusals) {
  const nlohmann::json solid = {{"generator", "solid:marble"}};
  const nlohmann::json synthesised = {{"generator", "synthesis:image"}};
  nlohmann::json atlas = {{"generator", "rd:spots"},
                          {"uv_layout", nlohmann::json::object()},
                          {"mesh", {{"source", "cow.obj"}}}};
  EXPECT_EQ(default_projection(solid, true), Projection::uv);
  EXPECT_EQ(default_projection(synthesised, true), Projection::uv);
  EXPECT_EQ(default_projection(solid, false), Projection::direct);
  EXPECT_EQ(default_projection(synthesised, false), Projection::triplanar);
  EXPECT_THROW(check_projection(Projection::uv, solid, false, "m.off"), core::Error);
  EXPECT_THROW(check_projection(Projection::direct, synthesised, true, "m.off"), core::Error);
  EXPECT_NO_THROW(check_projection(Projection::triplanar, synthesised, false, "m.off"));
  try {
    check_projection(Projection::triplanar, atlas, false, "m.off");
    FAIL() << "an atlas is not a tile";
  } catch (const core::Error& error) {
    EXPECT_NE(std::string(error.what()).find("cow.obj"), std::string::npos) << error.what();
  }
  EXPECT_EQ(parse_projection("triplanar"), Projection::triplanar);
  EXPECT_THROW(parse_projection("box"), core::Error);
}

}  // namespace
}  // namespace texgen::surfaces
