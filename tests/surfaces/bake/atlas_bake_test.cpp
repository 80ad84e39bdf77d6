// bake_atlas: where every texel samples the surface (inside charts, in the evaluated border,
// under overlapping charts), normal maps in tangent space, gutter filling, determinism,
// degenerate triangles and bad input.

#include "texgen/surfaces/bake/atlas_bake.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "texgen/core/error.hpp"
#include "texgen/procedural/solid.hpp"
#include "texgen/surfaces/mesh/generators.hpp"
#include "texgen/surfaces/mesh/tangent_frame.hpp"

namespace texgen::surfaces {
namespace {

/// colour = position mapped from the box [lo, hi] to [0, 1]^3; height = 0.
class PositionField : public core::Field {
 public:
  PositionField(const glm::dvec3& lo, const glm::dvec3& hi) : lo_(lo), hi_(hi) {}
  glm::vec3 color_at(const glm::dvec3& p) const { return glm::vec3((p - lo_) / (hi_ - lo_)); }
  void evaluate(std::span<const core::SurfaceSample> samples,
                std::span<core::FieldSample> out) const override {
    for (std::size_t i = 0; i < samples.size(); ++i) {
      out[i] = {};
      out[i].color = color_at(samples[i].position);
    }
  }
  float height_amplitude() const override { return 1.0f; }
  std::string generator() const override { return "test:position"; }
  nlohmann::json parameters() const override { return nlohmann::json::object(); }

 private:
  glm::dvec3 lo_, hi_;
};

/// height = slope_x * x + slope_y * y: a constant object-space gradient (slope_x, slope_y, 0).
class SlopeField : public core::Field {
 public:
  SlopeField(float slope_x, float slope_y, bool analytic)
      : slope_x_(slope_x), slope_y_(slope_y), analytic_(analytic) {}
  void evaluate(std::span<const core::SurfaceSample> samples,
                std::span<core::FieldSample> out) const override {
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const glm::dvec3 p = samples[i].position;
      out[i].color = glm::vec3(0.5f);
      out[i].height = slope_x_ * static_cast<float>(p.x) + slope_y_ * static_cast<float>(p.y);
      out[i].height_gradient = analytic_ ? glm::vec3(slope_x_, slope_y_, 0.0f) : glm::vec3(0.0f);
    }
  }
  float height_amplitude() const override {
    return 2.0f * (std::abs(slope_x_) + std::abs(slope_y_));
  }
  bool has_analytic_gradient() const override { return analytic_; }
  std::string generator() const override { return "test:slope"; }
  nlohmann::json parameters() const override { return {{"slope", {slope_x_, slope_y_}}}; }

 private:
  float slope_x_, slope_y_;
  bool analytic_;
};

std::vector<float> pixels(const OIIO::ImageBuf& image) {
  std::vector<float> values(image.spec().image_pixels() *
                            static_cast<std::size_t>(image.nchannels()));
  EXPECT_TRUE(image.get_pixels(image.roi(), OIIO::TypeDesc::FLOAT, values.data()));
  return values;
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

glm::dvec3 to_glm(const TriMesh::Point& p) {
  return {p[0], p[1], p[2]};
}

void bounding_box(const TriMesh& mesh, glm::dvec3& lo, glm::dvec3& hi) {
  lo = glm::dvec3(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (const auto vh : mesh.vertices()) {
    lo = glm::min(lo, to_glm(mesh.point(vh)));
    hi = glm::max(hi, to_glm(mesh.point(vh)));
  }
}

/// Corners and uvs of a face, in halfedge order.
struct Corners {
  glm::dvec3 p[3];
  glm::dvec2 uv[3];
};
Corners corners(const TriMesh& mesh, TriMesh::FaceHandle fh) {
  Corners c;
  int k = 0;
  for (const auto heh : mesh.fh_range(fh)) {
    c.p[k] = to_glm(mesh.point(mesh.to_vertex_handle(heh)));
    const auto& t = mesh.texcoord2D(heh);
    c.uv[k] = glm::dvec2(t[0], t[1]);
    ++k;
  }
  return c;
}

/// Barycentric coordinates of q in the uv triangle (Cramer's rule on uv differences).
glm::dvec3 uv_barycentric(const glm::dvec2 uv[3], const glm::dvec2& q) {
  const glm::dvec2 a = uv[1] - uv[0], b = uv[2] - uv[0], r = q - uv[0];
  const double det = a.x * b.y - a.y * b.x;
  const double s = (r.x * b.y - r.y * b.x) / det;
  const double t = (a.x * r.y - a.y * r.x) / det;
  return {1.0 - s - t, s, t};
}

glm::dvec2 texel_uv(int i, int j, int size) {
  return {(i + 0.5) / size, 1.0 - (j + 0.5) / size};
}

/// Nearest point of segment [a, b] to q.
glm::dvec2 nearest_on_segment(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& q) {
  const double t = std::clamp(glm::dot(q - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
  return a + t * (b - a);
}

SurfaceMesh one_triangle(const glm::dvec2 uv[3]) {
  RawMesh raw;
  raw.source = "triangle";
  raw.add_vertex({0.0, 0.0, 0.0});
  raw.add_vertex({2.0, 0.0, 0.0});
  raw.add_vertex({0.0, 3.0, 0.0});
  const std::uint32_t face[3] = {0, 1, 2};
  raw.add_face(face, std::span<const glm::dvec2>(uv, 3));
  return build_surface_mesh(raw);
}

/// A flat quad in z = 0 over [0,1]^2 with uv = (x, y), or u = 1 - x when `mirrored`.
SurfaceMesh flat_quad(bool mirrored) {
  RawMesh raw;
  raw.source = mirrored ? "mirrored quad" : "quad";
  for (const auto& p :
       {glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(1, 1, 0), glm::dvec3(0, 1, 0)}) {
    raw.add_vertex(p);
  }
  std::vector<glm::dvec2> uv;
  for (std::uint32_t v = 0; v < 4; ++v) {
    const glm::dvec3& p = raw.positions[v];
    uv.emplace_back(mirrored ? 1.0 - p.x : p.x, p.y);
  }
  const std::uint32_t face[4] = {0, 1, 2, 3};
  raw.add_face(face, uv);
  return build_surface_mesh(raw);
}

TEST(AtlasBake, MapsHaveTheSizeChannelsAndManifest) {
  const SurfaceMesh torus = build_surface_mesh(make_torus(16, 8));
  const auto marble = procedural::make_solid("marble", {}, {});
  const AtlasBake bake =
      bake_atlas(*marble, torus, {.size = 48, .name = "donut"}, 1, core::Progress::silent());
  for (const OIIO::ImageBuf* map :
       {&bake.set.basecolor, &bake.set.height, &bake.set.normal, &bake.coverage}) {
    EXPECT_EQ(map->spec().width, 48);
    EXPECT_EQ(map->spec().height, 48);
    EXPECT_EQ(map->spec().format, OIIO::TypeDesc::FLOAT);
  }
  EXPECT_EQ(bake.set.basecolor.nchannels(), 3);
  EXPECT_EQ(bake.set.height.nchannels(), 1);
  EXPECT_EQ(bake.set.normal.nchannels(), 3);
  EXPECT_EQ(bake.coverage.nchannels(), 1);
  EXPECT_EQ(bake.set.name, "donut");
  EXPECT_EQ(bake.set.height_amplitude, marble->height_amplitude());
  EXPECT_EQ(bake.set.manifest["generator"], "solid:marble");
  EXPECT_EQ(bake.set.manifest["domain"], "uv_atlas");
  EXPECT_EQ(bake.set.manifest["size"], 48);
  EXPECT_EQ(bake.set.manifest["texels"]["covered"], bake.covered_texels);
  EXPECT_TRUE(bake.set.manifest["timings_ms"]["bake"].is_number());
  // The torus's uvs tile [0,1]^2 exactly: every texel centre is inside a chart.
  EXPECT_EQ(bake.covered_texels, 48u * 48u);
}

TEST(AtlasBake, CoveredTexelsSampleTheBarycentricPointOfTheirUv) {
  const SurfaceMesh torus = build_surface_mesh(make_torus(12, 6));
  glm::dvec3 lo, hi;
  bounding_box(torus.mesh, lo, hi);
  const PositionField field(lo, hi);
  constexpr int kSize = 40;
  const AtlasBake bake = bake_atlas(field, torus, {.size = kSize}, 2, core::Progress::silent());
  const std::vector<float> color = pixels(bake.set.basecolor);
  std::size_t checked = 0;
  for (int j = 0; j < kSize; ++j) {
    for (int i = 0; i < kSize; ++i) {
      const glm::dvec2 q = texel_uv(i, j, kSize);
      // The lowest face whose uv triangle holds the texel centre (brute force).
      for (const auto fh : torus.mesh.faces()) {
        const Corners c = corners(torus.mesh, fh);
        const glm::dvec3 b = uv_barycentric(c.uv, q);
        if (std::min({b.x, b.y, b.z}) < -1e-12) continue;
        const glm::vec3 expected = field.color_at(b.x * c.p[0] + b.y * c.p[1] + b.z * c.p[2]);
        const std::size_t t = 3 * static_cast<std::size_t>(j * kSize + i);
        for (int k = 0; k < 3; ++k) {
          ASSERT_NEAR(color[t + static_cast<std::size_t>(k)], expected[k], 1e-6)
              << "texel " << i << "," << j << " face " << fh.idx();
        }
        ++checked;
        break;
      }
    }
  }
  EXPECT_EQ(checked, static_cast<std::size_t>(kSize * kSize));
}

TEST(AtlasBake, OverlappingChartsTakeTheLowestFace) {
  // make_cube maps all six quads onto the full uv square; faces 0 and 1 are the z = -1 quad.
  const SurfaceMesh cube = build_surface_mesh(make_cube(2.0));
  const PositionField field(glm::dvec3(-1.0), glm::dvec3(1.0));
  const AtlasBake bake = bake_atlas(field, cube, {.size = 16}, 2, core::Progress::silent());
  EXPECT_EQ(bake.covered_texels, 16u * 16u);
  const std::vector<float> color = pixels(bake.set.basecolor);
  for (std::size_t t = 0; t < color.size(); t += 3) {
    ASSERT_NEAR(color[t + 2], 0.0f, 1e-6f) << "texel " << t / 3 << " is not on the z = -1 face";
  }
}

TEST(AtlasBake, BorderTexelsSampleTheNearestChartPointWithinTheDilation) {
  const glm::dvec2 uv[3] = {{0.3, 0.3}, {0.7, 0.35}, {0.4, 0.75}};
  const SurfaceMesh mesh = one_triangle(uv);
  const PositionField field(glm::dvec3(0.0), glm::dvec3(2.0, 3.0, 1.0));
  constexpr int kSize = 32;
  constexpr int kDilation = 3;
  const AtlasBake bake = bake_atlas(field, mesh, {.size = kSize, .edge_dilation = kDilation}, 1,
                                    core::Progress::silent());
  const std::vector<float> color = pixels(bake.set.basecolor);
  const std::vector<float> coverage = pixels(bake.coverage);
  const Corners c = corners(mesh.mesh, *mesh.mesh.faces().begin());
  std::size_t border = 0;
  for (int j = 0; j < kSize; ++j) {
    for (int i = 0; i < kSize; ++i) {
      const glm::dvec2 q = texel_uv(i, j, kSize);
      const glm::dvec3 b = uv_barycentric(c.uv, q);
      const float cover = coverage[static_cast<std::size_t>(j * kSize + i)];
      if (std::min({b.x, b.y, b.z}) >= 0.0) {
        EXPECT_EQ(cover, 1.0f) << i << "," << j;
        continue;
      }
      glm::dvec2 nearest = nearest_on_segment(c.uv[0], c.uv[1], q);
      for (int k = 1; k < 3; ++k) {
        const glm::dvec2 candidate = nearest_on_segment(c.uv[k], c.uv[(k + 1) % 3], q);
        if (glm::length(candidate - q) < glm::length(nearest - q)) nearest = candidate;
      }
      const double distance = glm::length(nearest - q) * kSize;  // texels
      // Chebyshev distance <= dilation: certainly when the Euclidean one is, never beyond
      // sqrt(2) times it.
      if (distance <= kDilation) {
        EXPECT_EQ(cover, 0.5f) << i << "," << j;
      }
      if (distance > kDilation * std::sqrt(2.0)) {
        EXPECT_EQ(cover, 0.0f) << i << "," << j;
      }
      if (cover != 0.5f) continue;
      ++border;
      const glm::dvec3 nb = uv_barycentric(c.uv, nearest);
      const glm::vec3 expected = field.color_at(nb.x * c.p[0] + nb.y * c.p[1] + nb.z * c.p[2]);
      const std::size_t t = 3 * static_cast<std::size_t>(j * kSize + i);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(color[t + static_cast<std::size_t>(k)], expected[k], 1e-6) << i << "," << j;
      }
    }
  }
  EXPECT_EQ(border, bake.border_texels);
  EXPECT_GT(border, 0u);
}

TEST(AtlasBake, GutterTexelsAreFilledWithinTheRangeOfTheEvaluatedOnes) {
  const glm::dvec2 uv[3] = {{0.1, 0.1}, {0.3, 0.12}, {0.15, 0.3}};
  const SurfaceMesh mesh = one_triangle(uv);
  const PositionField field(glm::dvec3(-1.0), glm::dvec3(3.0, 4.0, 1.0));
  const auto marble = procedural::make_solid("marble", {}, {});
  for (const core::Field* f : std::vector<const core::Field*>{&field, marble.get()}) {
    const AtlasBake bake = bake_atlas(*f, mesh, {.size = 37}, 2, core::Progress::silent());
    const std::vector<float> coverage = pixels(bake.coverage);
    ASSERT_GT(std::count(coverage.begin(), coverage.end(), 0.0f), 37 * 37 / 2);
    const std::vector<float> color = pixels(bake.set.basecolor);
    const std::vector<float> height = pixels(bake.set.height);
    const std::vector<float> normal = pixels(bake.set.normal);
    // Push-pull only averages and interpolates: gutter values stay inside the evaluated range.
    glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-lo);
    for (std::size_t t = 0; t < coverage.size(); ++t) {
      if (coverage[t] == 0.0f) continue;
      const glm::vec3 c(color[3 * t], color[3 * t + 1], color[3 * t + 2]);
      lo = glm::min(lo, c);
      hi = glm::max(hi, c);
    }
    for (std::size_t t = 0; t < coverage.size(); ++t) {
      const glm::vec3 c(color[3 * t], color[3 * t + 1], color[3 * t + 2]);
      const glm::vec3 n(normal[3 * t], normal[3 * t + 1], normal[3 * t + 2]);
      ASSERT_TRUE(std::isfinite(height[t])) << t;
      for (int k = 0; k < 3; ++k) {
        ASSERT_GE(c[k], lo[k] - 1e-6f) << t;
        ASSERT_LE(c[k], hi[k] + 1e-6f) << t;
      }
      ASSERT_GT(glm::length(c), 0.0f) << t;
      ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f) << t;
      ASSERT_GT(n.z, 0.0f) << t;
    }
  }
}

TEST(AtlasBake, ThreadCountDoesNotChangeTheBytes) {
  const SurfaceMesh sphere = build_surface_mesh(make_uv_sphere(12, 24));
  const auto marble = procedural::make_solid("marble", {}, {});
  const AtlasBakeOptions options{.size = 160};
  const AtlasBake one = bake_atlas(*marble, sphere, options, 1, core::Progress::silent());
  const AtlasBake two = bake_atlas(*marble, sphere, options, 2, core::Progress::silent());
  EXPECT_TRUE(same_bits(pixels(one.set.basecolor), pixels(two.set.basecolor)));
  EXPECT_TRUE(same_bits(pixels(one.set.height), pixels(two.set.height)));
  EXPECT_TRUE(same_bits(pixels(one.set.normal), pixels(two.set.normal)));
  EXPECT_TRUE(same_bits(pixels(one.coverage), pixels(two.coverage)));
  // The sphere's polar triangles leave gutters, so push-pull ran too.
  EXPECT_LT(one.covered_texels, 160u * 160u);
}

TEST(AtlasBake, NormalMapIsTheHeightGradientInTangentSpace) {
  constexpr float kSlopeX = 0.75f, kSlopeY = -0.4f;
  for (const bool mirrored : {false, true}) {
    for (const bool analytic : {true, false}) {
      SCOPED_TRACE(std::string(mirrored ? "mirrored" : "plain") +
                   (analytic ? ", analytic" : ", numeric"));
      const SlopeField field(kSlopeX, kSlopeY, analytic);
      const AtlasBake bake =
          bake_atlas(field, flat_quad(mirrored), {.size = 8}, 1, core::Progress::silent());
      // Tangent along +u: +x, or -x on the mirrored quad; bitangent +y either way.
      const float along_tangent = mirrored ? -kSlopeX : kSlopeX;
      const glm::vec3 expected = glm::normalize(glm::vec3(-along_tangent, -kSlopeY, 1.0f));
      const std::vector<float> normal = pixels(bake.set.normal);
      for (std::size_t t = 0; t < normal.size(); t += 3) {
        for (int k = 0; k < 3; ++k) {
          ASSERT_NEAR(normal[t + static_cast<std::size_t>(k)], expected[k], 1e-5f) << t / 3;
        }
      }
    }
  }
}

TEST(AtlasBake, DegenerateTrianglesGiveFiniteMaps) {
  RawMesh raw;
  raw.source = "degenerate";
  for (const auto& p : {glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0),
                        glm::dvec3(2, 0, 0), glm::dvec3(3, 0, 0), glm::dvec3(4, 0, 0),
                        glm::dvec3(0, 0, 5), glm::dvec3(1, 0, 5), glm::dvec3(0, 1, 5)}) {
    raw.add_vertex(p);
  }
  const std::uint32_t good[3] = {0, 1, 2};
  const glm::dvec2 good_uv[3] = {{0.1, 0.1}, {0.4, 0.1}, {0.1, 0.4}};
  const std::uint32_t flat[3] = {3, 4, 5};  // collinear corners, real uv area
  const glm::dvec2 flat_uv[3] = {{0.6, 0.6}, {0.9, 0.6}, {0.6, 0.9}};
  const std::uint32_t no_uv_area[3] = {6, 7, 8};  // all corners on one uv point
  const glm::dvec2 point_uv[3] = {{0.5, 0.2}, {0.5, 0.2}, {0.5, 0.2}};
  raw.add_face(good, good_uv);
  raw.add_face(flat, flat_uv);
  raw.add_face(no_uv_area, point_uv);
  const SurfaceMesh mesh = build_surface_mesh(raw);
  ASSERT_EQ(mesh.mesh.n_faces(), 3u);
  for (const bool analytic : {true, false}) {
    const SlopeField field(0.5f, 0.25f, analytic);
    const AtlasBake bake = bake_atlas(field, mesh, {.size = 32}, 2, core::Progress::silent());
    EXPECT_GT(bake.covered_texels, 0u);
    for (const OIIO::ImageBuf* map : {&bake.set.basecolor, &bake.set.height, &bake.set.normal}) {
      for (const float value : pixels(*map)) ASSERT_TRUE(std::isfinite(value));
    }
  }
}

TEST(AtlasBake, ProgressAdvancesOncePerRow) {
  const SurfaceMesh torus = build_surface_mesh(make_torus(8, 4));
  const auto marble = procedural::make_solid("marble", {}, {});
  core::Progress progress("bake", 24, false);
  (void)bake_atlas(*marble, torus, {.size = 24}, 2, progress);
  EXPECT_EQ(progress.done(), 24u);
}

void expect_error(const std::function<void()>& bake, const std::string& fragment) {
  try {
    bake();
    ADD_FAILURE() << "no error, expected one mentioning '" << fragment << "'";
  } catch (const core::Error& error) {
    EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
  }
}

TEST(AtlasBake, RejectsBadInputWithAClearMessage) {
  const auto marble = procedural::make_solid("marble", {}, {});
  const SurfaceMesh torus = build_surface_mesh(make_torus(8, 4));
  const core::Field* field = marble.get();
  const auto bake = [field](const SurfaceMesh& mesh, AtlasBakeOptions options, int threads = 1) {
    return [field, mesh = &mesh, options, threads] {
      (void)bake_atlas(*field, *mesh, options, threads, core::Progress::silent());
    };
  };
  expect_error(bake(torus, {.size = 0}), "from 1 to 16384");
  expect_error(bake(torus, {.size = 16385}), "from 1 to 16384");
  expect_error(bake(torus, {.size = 8, .edge_dilation = -1}), "from 0 to 64");
  expect_error(bake(torus, {.size = 8, .name = "a/b"}), "a/b");
  expect_error(bake(torus, {.size = 8}, -1), "must be >= 0");
  const SurfaceMesh no_uvs = build_surface_mesh(make_nonmanifold_fan());
  expect_error(bake(no_uvs, {.size = 8}), "no texture coordinates");
  const SurfaceMesh empty;
  expect_error(bake(empty, {.size = 8}), "no faces");
  const glm::dvec2 outside[3] = {{2.0, 2.0}, {3.0, 2.0}, {2.0, 3.0}};
  const SurfaceMesh off_atlas = one_triangle(outside);
  expect_error(bake(off_atlas, {.size = 8}), "uvs must lie in [0, 1]^2");
}

}  // namespace
}  // namespace texgen::surfaces
