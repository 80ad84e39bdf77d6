// Golden images: small fixed scenes rendered with colour and every AOV, compared with the
// files in tests/preview/data/golden/ (written by write_preview: <scene>.png 8-bit sRGB,
// <scene>_normal.exr, _uv.exr, _depth.exr, _albedo.exr float) under explicit per-AOV
// tolerances, not byte equality, so that another SIMD level or Embree build passes while a
// real change in shading, sampling, filtering or geometry fails.
//
// Regenerating (after an intended change of the images; review the new files before
// committing them):
//   TEXGEN_UPDATE_GOLDEN=1 build/<dir>/tests/preview_tests --gtest_filter='RenderGolden*'
// rewrites the files in the source tree and reports each test as skipped ("golden updated").
// A normal run never writes there.
//
// Tolerances (pixels where the golden and the new render both hit, except for colour):
//   colour (sRGB-encoded, 0..1): mean |difference| over all values < 1/255, and the 99th
//     percentile of each pixel's largest channel difference < 4/255;
//   normal: angle < 0.5 degree;  uv: |difference| < 1e-4;  depth: relative difference < 1e-4;
//   albedo: largest channel difference < 1/255;
//   hit or miss (depth > 0) may differ at no more than 0.5% of the pixels, and each AOV may
//   exceed its tolerance at no more than 0.5% of the common hits: pixels on silhouettes and
//   box edges where float traversal may pick the neighbouring triangle on another machine.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>

#include "render_test_support.hpp"
#include "texgen/surfaces/preview/output.hpp"
#include "texgen/surfaces/preview/render.hpp"

namespace texgen::surfaces {
namespace {

namespace fs = std::filesystem;

constexpr int kSize = 80;
constexpr double kOutlierFraction = 0.005;

fs::path golden_folder() {
  return fs::path(TEXGEN_SOURCE_DIR) / "tests" / "preview" / "data" / "golden";
}

bool updating_golden() {
  const char* flag = std::getenv("TEXGEN_UPDATE_GOLDEN");
  return flag != nullptr && std::string(flag) == "1";
}

RenderSettings golden_settings(int spp) {
  RenderSettings settings;
  settings.width = settings.height = kSize;
  settings.spp = spp;
  settings.threads = 2;
  settings.aovs = {true, true, true, true};
  return settings;
}

double wave(double x) {
  return std::sin(2.0 * std::numbers::pi * x);
}

// Scene 1: the built-in sphere with closed-form "marble" maps (veins warped by sines, all
// periodic in u and v so the maps tile), bump mapped, under the studio lights.
PreviewFrame render_marble_sphere() {
  const auto veins = [](double u, double v) {
    const double t = 0.5 + 0.5 * wave(3.0 * u + 0.6 * wave(2.0 * v) + 0.15 * wave(7.0 * u + v));
    return t * t * t;
  };
  const core::TextureSet set = testing::make_set(
      128,
      [&](double u, double v) {
        return glm::mix(glm::dvec3(0.85, 0.82, 0.76), glm::dvec3(0.25, 0.22, 0.24), veins(u, v));
      },
      [&](double u, double v) { return -0.004 * veins(u, v); },
      [](double, double) { return glm::dvec3(0.0, 0.0, 1.0); });
  const PreviewMaps maps(set);
  const PreviewScene scene(preview_sphere_mesh());
  PreviewSurface surface;
  surface.maps = &maps;
  surface.normals = NormalSource::bump;
  surface.material.ks = glm::vec3(0.6f);
  surface.material.shininess = 16.0;  // a broad highlight: specular changes show
  // Framed by the sphere itself (radius 1), not by its bounding box's circumsphere.
  const Camera camera = frame_bounding_sphere(glm::dvec3(0.0), 1.0, 1.0);
  const LightRig rig =
      studio_lights(glm::dvec3(0.0), 1.0, glm::normalize(camera.eye - camera.target));
  return render_preview(scene, surface, rig, camera, golden_settings(1));
}

/// Appends an axis-aligned box of six separate quads (flat normals), uv 0..1 per face.
void add_box(RawMesh& raw, const glm::dvec3& lo, const glm::dvec3& hi) {
  const glm::dvec2 uvs[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  // Each face: a corner and two edges, counter-clockwise seen from outside.
  const glm::dvec3 d = hi - lo;
  const glm::dvec3 faces[6][3] = {
      {{lo.x, lo.y, hi.z}, {d.x, 0, 0}, {0, d.y, 0}},   // +z
      {{hi.x, lo.y, lo.z}, {-d.x, 0, 0}, {0, d.y, 0}},  // -z
      {{hi.x, lo.y, hi.z}, {0, 0, -d.z}, {0, d.y, 0}},  // +x
      {{lo.x, lo.y, lo.z}, {0, 0, d.z}, {0, d.y, 0}},   // -x
      {{lo.x, hi.y, hi.z}, {d.x, 0, 0}, {0, 0, -d.z}},  // +y
      {{lo.x, lo.y, lo.z}, {d.x, 0, 0}, {0, 0, d.z}},   // -y
  };
  for (const auto& face : faces) {
    const std::uint32_t a = raw.add_vertex(face[0]);
    const std::uint32_t b = raw.add_vertex(face[0] + face[1]);
    const std::uint32_t c = raw.add_vertex(face[0] + face[1] + face[2]);
    const std::uint32_t e = raw.add_vertex(face[0] + face[2]);
    const std::uint32_t quad[4] = {a, b, c, e};
    raw.add_face(quad, uvs);
  }
}

// Scene 2: a checkered floor with a box standing on it, a normal-mapped ripple, a shadowing
// spot light and a soft-shadowing area light, 4 samples per pixel.
PreviewFrame render_box_on_floor() {
  RawMesh raw;
  raw.source = "box on floor";
  const std::uint32_t floor[4] = {raw.add_vertex({-2, 0, 2}), raw.add_vertex({2, 0, 2}),
                                  raw.add_vertex({2, 0, -2}), raw.add_vertex({-2, 0, -2})};
  const glm::dvec2 floor_uvs[4] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  raw.add_face(floor, floor_uvs);
  add_box(raw, {-0.5, 0.0, -0.5}, {0.5, 1.0, 0.5});
  const PreviewScene scene(build_surface_mesh(raw));
  const core::TextureSet set = testing::make_set(
      64,
      [](double u, double v) {
        const bool dark =
            (static_cast<int>(std::floor(4 * u)) + static_cast<int>(std::floor(4 * v))) % 2;
        return dark ? glm::dvec3(0.15, 0.2, 0.3) : glm::dvec3(0.8, 0.75, 0.6);
      },
      [](double, double) { return 0.0; },
      [](double u, double) { return glm::normalize(glm::dvec3(0.25 * wave(8.0 * u), 0.0, 1.0)); });
  const PreviewMaps maps(set);
  PreviewSurface surface;
  surface.maps = &maps;
  surface.normals = NormalSource::normal_map;
  LightRig rig;
  rig.global_ambient = glm::vec3(0.04f);
  Light spot = testing::make_light(LightKind::spot, 0.9, 0.6);
  spot.position = {-1.5, 4.0, -1.5};  // behind the box: its shadow falls towards us
  spot.direction = glm::normalize(glm::dvec3(0.0, 0.3, 0.0) - spot.position);
  spot.cutoff_degrees = 35.0;
  spot.exponent = 6.0;
  Light area = testing::make_light(LightKind::area, 0.35, 0.2);
  area.position = {2.5, 3.0, 0.5};
  area.edge_u = {1.0, 0.0, 0.0};
  area.edge_v = {0.0, 0.0, 1.0};
  area.samples = 3;
  rig.lights = {spot, area};
  Camera camera;
  camera.eye = {2.5, 2.8, 4.5};
  camera.target = {0.0, 0.4, 0.0};
  camera.vertical_fov_degrees = 45.0;
  return render_preview(scene, surface, rig, camera, golden_settings(4));
}

/// Pass/fail of one AOV: how many common hits exceed the tolerance, the largest difference.
struct AovResult {
  int over = 0;
  double largest = 0.0;
};

void expect_within(const std::string& what, const AovResult& result, int common, double limit) {
  EXPECT_LE(result.over, static_cast<int>(kOutlierFraction * common))
      << what << ": " << result.over << " of " << common << " hit pixels exceed the tolerance "
      << limit << " (largest " << result.largest << ")";
}

void compare_with_golden(const std::string& name, const PreviewFrame& frame) {
  const fs::path golden = golden_folder() / (name + ".png");
  if (updating_golden()) {
    fs::create_directories(golden_folder());
    write_preview(frame, golden);
    GTEST_SKIP() << "golden updated: " << golden;
  }
  const fs::path fresh_folder = fs::path(::testing::TempDir()) / ("texgen_golden_" + name);
  fs::create_directories(fresh_folder);
  const fs::path fresh = fresh_folder / (name + ".png");
  write_preview(frame, fresh);  // through the same writer, so colour is compared as stored

  const auto load = [&](const fs::path& path) {
    OIIO::ImageBuf image = testing::read_float_image(path);
    EXPECT_TRUE(image.initialized())
        << "cannot read " << path << " (create it with TEXGEN_UPDATE_GOLDEN=1, see the top "
        << "of render_golden_test.cpp)";
    return image;
  };
  const auto aov = [](const fs::path& png, const std::string& suffix) {
    return png.parent_path() / (png.stem().string() + "_" + suffix + ".exr");
  };
  const OIIO::ImageBuf want_color = load(golden), got_color = load(fresh);
  const OIIO::ImageBuf want_normal = load(aov(golden, "normal")), got_normal = frame.normal;
  const OIIO::ImageBuf want_uv = load(aov(golden, "uv")), got_uv = frame.uv;
  const OIIO::ImageBuf want_depth = load(aov(golden, "depth")), got_depth = frame.depth;
  const OIIO::ImageBuf want_albedo = load(aov(golden, "albedo")), got_albedo = frame.albedo;
  if (::testing::Test::HasFailure()) return;
  ASSERT_EQ(want_color.spec().width, kSize);
  ASSERT_EQ(want_color.spec().height, kSize);

  double color_sum = 0.0;
  std::vector<double> color_pixel;
  int coverage_mismatch = 0, common = 0;
  AovResult normal, uv, depth, albedo;
  const auto track = [](AovResult& r, double difference, double limit) {
    r.largest = std::max(r.largest, difference);
    if (!(difference < limit)) ++r.over;
  };
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const glm::dvec3 dc =
          glm::abs(testing::pixel(want_color, x, y) - testing::pixel(got_color, x, y));
      color_sum += dc.x + dc.y + dc.z;
      color_pixel.push_back(std::max({dc.x, dc.y, dc.z}));
      const double want_t = testing::pixel(want_depth, x, y).x;
      const double got_t = testing::pixel(got_depth, x, y).x;
      if ((want_t > 0.0) != (got_t > 0.0)) ++coverage_mismatch;
      if (!(want_t > 0.0 && got_t > 0.0)) continue;
      ++common;
      const glm::dvec3 wn = testing::pixel(want_normal, x, y),
                       gn = testing::pixel(got_normal, x, y);
      const double cosine =
          std::clamp(glm::dot(wn, gn) / (glm::length(wn) * glm::length(gn)), -1.0, 1.0);
      track(normal, std::acos(cosine) * 180.0 / std::numbers::pi, 0.5);
      const glm::dvec3 du = glm::abs(testing::pixel(want_uv, x, y) - testing::pixel(got_uv, x, y));
      track(uv, std::max(du.x, du.y), 1e-4);
      track(depth, std::abs(want_t - got_t) / want_t, 1e-4);
      const glm::dvec3 da =
          glm::abs(testing::pixel(want_albedo, x, y) - testing::pixel(got_albedo, x, y));
      track(albedo, std::max({da.x, da.y, da.z}), 1.0 / 255.0);
    }
  }
  const double pixels = static_cast<double>(kSize) * kSize;
  EXPECT_LT(color_sum / (3.0 * pixels), 1.0 / 255.0) << name << " colour mean difference";
  EXPECT_LT(testing::percentile(color_pixel, 0.99), 4.0 / 255.0)
      << name << " colour 99th percentile difference";
  EXPECT_LE(coverage_mismatch, static_cast<int>(kOutlierFraction * pixels))
      << name << ": hit/miss differs at " << coverage_mismatch << " pixels";
  EXPECT_GT(common, static_cast<int>(0.2 * pixels)) << name << ": the object should fill the view";
  expect_within(name + " normal (degrees)", normal, common, 0.5);
  expect_within(name + " uv", uv, common, 1e-4);
  expect_within(name + " depth (relative)", depth, common, 1e-4);
  expect_within(name + " albedo", albedo, common, 1.0 / 255.0);
  fs::remove_all(fresh_folder);
}

TEST(RenderGolden, MarbleSphereUnderStudioLightsMatchesItsGolden) {
  compare_with_golden("marble_sphere", render_marble_sphere());
}

TEST(RenderGolden, BoxOnFloorWithSpotAndAreaLightMatchesItsGolden) {
  compare_with_golden("box_on_floor", render_box_on_floor());
}

}  // namespace
}  // namespace texgen::surfaces
