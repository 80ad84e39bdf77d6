// Synthesis over a surface: coordinates inside the exemplar, the same result at any thread
// count, coherent patches, the exemplar's up following the direction asked for, seams that
// do not show in the atlas bake, and refusals.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <tbb/task_arena.h>
#include <glm/geometric.hpp>

#include "../../surfaces/bake/seam_agreement_checks.hpp"
#include "synthesis_test_images.hpp"
#include "texgen/core/error.hpp"
#include "texgen/surfaces/mesh/generators.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"
#include "texgen/synthesis/surface/synthesize_surface.hpp"
#include "texgen/synthesis/transfer/surface_field.hpp"

namespace texgen::synthesis {
namespace {

surfaces::SurfaceMesh unit_square(int n) {
  return surfaces::build_surface_mesh(surfaces::make_unit_square(static_cast<std::size_t>(n)));
}

/// Horizontal stripes 8 texels apart (a sine across the rows), grey.
Exemplar stripe_exemplar(int size) {
  OIIO::ImageBuf image(OIIO::ImageSpec(size, size, 3, OIIO::TypeDesc::FLOAT));
  std::vector<float> pixels(static_cast<std::size_t>(size) * size * 3);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      for (int c = 0; c < 3; ++c)
        pixels[(static_cast<std::size_t>(y) * size + x) * 3 + c] =
            0.5f + 0.4f * static_cast<float>(std::sin(2.0 * 3.14159265358979 * y / 8.0));
  image.set_pixels(image.roi(), OIIO::TypeDesc::FLOAT, pixels.data());
  return make_exemplar(image, "stripes");
}

SurfaceOptions small_options() {
  SurfaceOptions options;
  options.texel_size = 1.0 / 128.0;  // about 9k vertices on the unit square
  options.iterations = 3;
  return options;
}

SurfaceSynthesis run(const Exemplar& exemplar, const surfaces::TriMesh& mesh,
                     const SurfaceOptions& options, int threads = 2) {
  tbb::task_arena arena(threads);
  SurfaceSynthesis out;
  arena.execute(
      [&] { out = synthesize_surface(exemplar, mesh, options, core::Progress::silent()); });
  return out;
}

TEST(SurfaceSynthesis, EveryCoordinateLiesInsideTheExemplarAndFramesAreTangent) {
  const Exemplar exemplar = testing::blob_exemplar(64, 64);
  const surfaces::TriMesh sphere =
      surfaces::build_surface_mesh(surfaces::make_uv_sphere(16, 32, 1.0)).mesh;
  SurfaceOptions options = small_options();
  options.texel_size = 1.0 / 40.0;
  const SurfaceSynthesis result = run(exemplar, sphere, options);
  ASSERT_EQ(result.coord.size(), result.mesh.n_vertices());
  ASSERT_GT(result.coord.size(), 1000u);
  for (std::size_t i = 0; i < result.coord.size(); ++i) {
    EXPECT_GE(result.coord[i].x, 0.0f);
    EXPECT_GE(result.coord[i].y, 0.0f);
    EXPECT_LE(result.coord[i].x, 63.0f);
    EXPECT_LE(result.coord[i].y, 63.0f);
    const surfaces::TriMesh::Normal& m =
        result.mesh.normal(surfaces::TriMesh::VertexHandle(static_cast<int>(i)));
    const glm::dvec3 n = glm::normalize(glm::dvec3(m[0], m[1], m[2]));
    EXPECT_NEAR(glm::length(result.up[i]), 1.0, 1e-6);
    EXPECT_NEAR(glm::dot(result.up[i], n), 0.0, 1e-6);
    EXPECT_NEAR(glm::dot(result.right[i], result.up[i]), 0.0, 1e-6);
  }
  EXPECT_EQ(std::abs(result.report.direction.index_sum), 2.0);  // a sphere's field turns twice
}

TEST(SurfaceSynthesis, SameSeedGivesTheSameCoordinatesAtOneAndTwoThreads) {
  const Exemplar exemplar = testing::blob_exemplar(64, 64);
  const surfaces::TriMesh square = unit_square(16).mesh;
  const SurfaceSynthesis one = run(exemplar, square, small_options(), 1);
  const SurfaceSynthesis two = run(exemplar, square, small_options(), 2);
  EXPECT_EQ(one.coord, two.coord);
  SurfaceOptions other = small_options();
  other.seed = 2;
  EXPECT_NE(run(exemplar, square, other).coord, one.coord);
}

TEST(SurfaceSynthesis, GrowsContinuousExemplarPatches) {
  // Random coordinates would make almost no edge coherent (a neighbour within one texel of
  // the offset is a 1-in-3000 chance on a 64^2 exemplar); synthesis keeps patches whole.
  const Exemplar exemplar = testing::blob_exemplar(64, 64);
  const SurfaceSynthesis result = run(exemplar, unit_square(16).mesh, small_options());
  EXPECT_GT(result.report.coherent_edges, 0.3);
  const SurfaceLevelReport& finest = result.report.levels.front();
  EXPECT_EQ(finest.level, 0);
  EXPECT_GT(finest.mean_disc_size, 10.0);
  EXPECT_LT(finest.mean_match_error, 0.02);
}

/// Mean squared colour difference between field samples one texel apart along `step`.
double variation_along(const core::Field& field, glm::dvec3 step) {
  std::vector<core::SurfaceSample> a, b;
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i) {
      core::SurfaceSample s;
      s.position = {0.2 + 0.03 * i, 0.2 + 0.03 * j, 0.0};
      a.push_back(s);
      s.position += step;
      b.push_back(s);
    }
  std::vector<core::FieldSample> fa(a.size()), fb(b.size());
  field.evaluate(a, fa);
  field.evaluate(b, fb);
  double sum = 0.0;
  for (std::size_t k = 0; k < fa.size(); ++k) {
    const glm::vec3 d = fa[k].color - fb[k].color;
    sum += static_cast<double>(glm::dot(d, d));
  }
  return sum / static_cast<double>(fa.size());
}

TEST(SurfaceSynthesis, TheExemplarsUpFollowsTheAxisAsked) {
  const Exemplar exemplar = stripe_exemplar(64);
  const surfaces::TriMesh square = unit_square(16).mesh;
  const double texel = small_options().texel_size;
  for (const glm::dvec3 axis : {glm::dvec3(0, 1, 0), glm::dvec3(1, 0, 0)}) {
    SurfaceOptions options = small_options();
    options.direction.axis = axis;
    const auto field = make_surface_field(exemplar, run(exemplar, square, options), 2.0, {});
    // Stripes run across the exemplar's up: colour stays along them, changes along up.
    const glm::dvec3 across = glm::cross(axis, glm::dvec3(0, 0, 1));
    const double along_stripes = variation_along(*field, 2.0 * texel * across);
    const double along_up = variation_along(*field, 2.0 * texel * axis);
    EXPECT_LT(along_stripes, 0.1 * along_up) << "axis " << axis.x << "," << axis.y;
  }
}

TEST(SurfaceSynthesis, AtlasSeamsDoNotShow) {
  const Exemplar exemplar = testing::blob_exemplar(64, 64);
  const surfaces::SurfaceMesh sphere =
      surfaces::build_surface_mesh(surfaces::make_uv_sphere(16, 32, 1.0));
  SurfaceOptions options = small_options();
  options.texel_size = 1.0 / 40.0;
  const auto field = make_surface_field(exemplar, run(exemplar, sphere.mesh, options), 2.0, {});
  surfaces::seam_checks::expect_seams_invisible(sphere, 512, *field);
}

TEST(SurfaceSynthesis, RefusesATexelSizeNeedingTooManyVertices) {
  const Exemplar exemplar = testing::blob_exemplar(64, 64);
  SurfaceOptions options = small_options();
  options.texel_size = 1e-4;
  options.max_vertices = 10000;
  try {
    run(exemplar, unit_square(4).mesh, options);
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("--texel-size"), std::string::npos) << e.what();
  }
}

TEST(SurfaceSynthesis, RefusesOptionsOutOfRange) {
  const Exemplar exemplar = testing::blob_exemplar(64, 64);
  SurfaceOptions options = small_options();
  options.vertex_spacing = 0.5;
  EXPECT_THROW(check_surface_options(exemplar, options), core::Error);
  options = small_options();
  options.texel_size = -1.0;
  EXPECT_THROW(check_surface_options(exemplar, options), core::Error);
  options = small_options();
  options.neighbourhood = 71;
  EXPECT_THROW(check_surface_options(exemplar, options), core::Error);
  EXPECT_THROW(check_surface_options(testing::blob_exemplar(5, 5), small_options()), core::Error);
}

}  // namespace
}  // namespace texgen::synthesis
