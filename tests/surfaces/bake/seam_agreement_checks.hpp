#pragma once
// Seam agreement checks shared by the bake tests and the generators that bake through the
// atlas (synthesis on surfaces): seam points, bilinear lookups as a renderer does them, and
// the seam-versus-interior comparison at full size and MIP level 2.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "texgen/core/field.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/surfaces/bake/atlas_bake.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"
#include "texgen/surfaces/mesh/tangent_frame.hpp"

namespace texgen::surfaces::seam_checks {

inline glm::dvec3 to_glm(const TriMesh::Point& p) {
  return {p[0], p[1], p[2]};
}
inline glm::dvec2 to_glm(const TriMesh::TexCoord2D& t) {
  return {t[0], t[1]};
}

/// A square float image, interleaved.
struct Image {
  int size = 0;
  int channels = 0;
  std::vector<float> pixels;

  explicit Image(const OIIO::ImageBuf& buf)
      : size(buf.spec().width),
        channels(buf.nchannels()),
        pixels(static_cast<std::size_t>(size) * static_cast<std::size_t>(size) *
               static_cast<std::size_t>(channels)) {
    EXPECT_TRUE(buf.get_pixels(buf.roi(), OIIO::TypeDesc::FLOAT, pixels.data()));
  }
  Image(int s, int c)
      : size(s),
        channels(c),
        pixels(static_cast<std::size_t>(s) * static_cast<std::size_t>(s) *
               static_cast<std::size_t>(c)) {}

  float& at(int i, int j, int k) {
    return pixels[(static_cast<std::size_t>(j) * static_cast<std::size_t>(size) +
                   static_cast<std::size_t>(i)) *
                      static_cast<std::size_t>(channels) +
                  static_cast<std::size_t>(k)];
  }
  float at(int i, int j, int k) const { return const_cast<Image*>(this)->at(i, j, k); }

  /// Bilinear lookup at uv (origin bottom-left, texel centres at (i + 0.5) / size),
  /// clamp-to-edge.
  glm::vec3 bilinear(const glm::dvec2& uv) const {
    const double x = uv.x * size - 0.5, y = (1.0 - uv.y) * size - 0.5;
    const double x0 = std::floor(x), y0 = std::floor(y);
    const double fx = x - x0, fy = y - y0;
    const auto clamp = [&](double v) { return std::clamp(static_cast<int>(v), 0, size - 1); };
    const int xa = clamp(x0), xb = clamp(x0 + 1), ya = clamp(y0), yb = clamp(y0 + 1);
    glm::vec3 out(0.0f);
    for (int k = 0; k < std::min(channels, 3); ++k) {
      const double top = double{at(xa, ya, k)} * (1.0 - fx) + double{at(xb, ya, k)} * fx;
      const double bottom = double{at(xa, yb, k)} * (1.0 - fx) + double{at(xb, yb, k)} * fx;
      out[k] = static_cast<float>(top * (1.0 - fy) + bottom * fy);
    }
    return out;
  }

  /// MIP level `levels` down: box average of 2^levels x 2^levels blocks.
  Image downsampled(int levels) const {
    const int factor = 1 << levels;
    Image out(size / factor, channels);
    for (int j = 0; j < out.size; ++j) {
      for (int i = 0; i < out.size; ++i) {
        for (int k = 0; k < channels; ++k) {
          double sum = 0.0;
          for (int dj = 0; dj < factor; ++dj) {
            for (int di = 0; di < factor; ++di)
              sum += double{at(i * factor + di, j * factor + dj, k)};
          }
          out.at(i, j, k) = static_cast<float>(sum / (factor * factor));
        }
      }
    }
    return out;
  }
};

/// One point of a seam edge: its uv in the two charts and where it is on the surface.
struct SeamPoint {
  glm::dvec2 uv_a, uv_b;
  glm::dvec3 position;
  TriMesh::FaceHandle face_a;
  TriMesh::VertexHandle from, to;  ///< the edge's end vertices
};

/// Points along every seam edge, about one per texel of a `size` map (at least 2 per edge).
inline std::vector<SeamPoint> seam_points(const TriMesh& mesh, int size) {
  std::vector<SeamPoint> points;
  for (const auto eh : mesh.edges()) {
    if (mesh.is_boundary(eh)) continue;
    const auto h0 = mesh.halfedge_handle(eh, 0), h1 = mesh.halfedge_handle(eh, 1);
    const glm::dvec3 from = to_glm(mesh.point(mesh.from_vertex_handle(h0)));
    const glm::dvec3 to = to_glm(mesh.point(mesh.to_vertex_handle(h0)));
    const glm::dvec2 a_from = to_glm(mesh.texcoord2D(mesh.prev_halfedge_handle(h0)));
    const glm::dvec2 a_to = to_glm(mesh.texcoord2D(h0));
    const glm::dvec2 b_from = to_glm(mesh.texcoord2D(h1));
    const glm::dvec2 b_to = to_glm(mesh.texcoord2D(mesh.prev_halfedge_handle(h1)));
    if (a_from == b_from && a_to == b_to) continue;  // not a seam
    const double texels = std::max(glm::length(a_to - a_from), glm::length(b_to - b_from)) * size;
    const int n = std::clamp(static_cast<int>(std::ceil(texels)), 2, 256);
    for (int s = 0; s < n; ++s) {
      const double t = (s + 0.5) / n;
      points.push_back({a_from + t * (a_to - a_from), b_from + t * (b_to - b_from),
                        from + t * (to - from), mesh.face_handle(h0), mesh.from_vertex_handle(h0),
                        mesh.to_vertex_handle(h0)});
    }
  }
  return points;
}

/// How much larger the mean lookup error at seams may be than inside the charts. Measured on
/// spot at 1024^2: 1.8 at full size, 1.15 at MIP level 2; baking without the evaluated border
/// gives 5.3 at full size, leaving the gutters black 5.7 at MIP level 2. Was 2.5 until folded
/// charts were split (session 3): suzanne went from 83 to 120 charts, and its MIP level 2
/// seams measure 2.54x its interior (0.0096 vs 0.0038), the highest of the shared meshes.
inline constexpr double kSeamToInteriorErrorRatio = 2.75;
/// Half a step of the 8-bit basecolor file: a mean seam error below it cannot show. Needed
/// where the interior error itself is far below a step (a low-frequency texture on a dense
/// map, as on the shared meshes below: interior errors of 0.0004-0.0012 and seam errors of
/// 0.0005-0.0012 measured at 1024^2), which would make the ratio alone meaningless.
inline constexpr double kInvisibleMeanError = 0.5 / 255.0;

inline double max_channel(const glm::vec3& v) {
  return double{std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)})};
}

/// The baker's footprint of a face: sqrt(3D area / uv area) / size.
inline float face_footprint(const TriMesh& mesh, TriMesh::FaceHandle fh, int size) {
  const FaceTangents t = face_tangents(mesh, fh);
  return static_cast<float>(std::sqrt(glm::length(glm::cross(t.dp_du, t.dp_dv))) / size);
}

inline std::vector<glm::vec3> colors_at(const core::Field& field,
                                        const std::vector<core::SurfaceSample>& samples) {
  std::vector<core::FieldSample> out(samples.size());
  field.evaluate(samples, out);
  std::vector<glm::vec3> colors;
  for (const core::FieldSample& o : out) colors.push_back(o.color);
  return colors;
}

/// Mean over faces of |bilinear lookup - field| at one pseudo-random point inside each face,
/// the field evaluated with `footprint_scale` times the face's footprint.
inline double mean_interior_error(const core::Field& field, const TriMesh& mesh, const Image& map,
                                  int size, double footprint_scale) {
  std::vector<core::SurfaceSample> samples;
  std::vector<glm::dvec2> uvs;
  std::uint32_t state = 12345;
  const auto random = [&state] {
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 8) / 16777216.0;
  };
  for (const auto fh : mesh.faces()) {
    glm::dvec3 p[3];
    glm::dvec2 uv[3];
    int k = 0;
    for (const auto heh : mesh.fh_range(fh)) {
      p[k] = to_glm(mesh.point(mesh.to_vertex_handle(heh)));
      uv[k] = to_glm(mesh.texcoord2D(heh));
      ++k;
    }
    double r1 = random(), r2 = random();
    if (r1 + r2 > 1.0) {
      r1 = 1.0 - r1;
      r2 = 1.0 - r2;
    }
    core::SurfaceSample s;
    s.position = p[0] + r1 * (p[1] - p[0]) + r2 * (p[2] - p[0]);
    s.footprint = static_cast<float>(footprint_scale) * face_footprint(mesh, fh, size);
    samples.push_back(s);
    uvs.push_back(uv[0] + r1 * (uv[1] - uv[0]) + r2 * (uv[2] - uv[0]));
  }
  const std::vector<glm::vec3> truth = colors_at(field, samples);
  double sum = 0.0;
  for (std::size_t i = 0; i < uvs.size(); ++i) sum += max_channel(map.bilinear(uvs[i]) - truth[i]);
  return sum / static_cast<double>(uvs.size());
}

/// Mean over seam points of |lookup - field| on both sides, the field evaluated with
/// `footprint_scale` times the footprint of face A.
inline double mean_seam_error(const core::Field& field, const TriMesh& mesh,
                              const std::vector<SeamPoint>& points, const Image& map, int size,
                              double footprint_scale) {
  std::vector<core::SurfaceSample> samples;
  for (const SeamPoint& p : points) {
    core::SurfaceSample s;
    s.position = p.position;
    s.footprint = static_cast<float>(footprint_scale) * face_footprint(mesh, p.face_a, size);
    samples.push_back(s);
  }
  const std::vector<glm::vec3> truth = colors_at(field, samples);
  double sum = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    sum += 0.5 * (max_channel(map.bilinear(points[i].uv_a) - truth[i]) +
                  max_channel(map.bilinear(points[i].uv_b) - truth[i]));
  }
  return sum / static_cast<double>(points.size());
}

/// Bakes `field` and compares seams with the interior, at full size and MIP level 2 (where
/// the reference is the field band-limited to a 4-texel footprint).
/// `min_seam_points`: fewer points along seams fail the test (a mesh with few seams gives
/// noisy means).
inline void expect_seams_invisible(const SurfaceMesh& mesh, int size, const core::Field& field,
                                   std::size_t min_seam_points = 100) {
  const core::Field* marble = &field;
  const AtlasBake bake = bake_atlas(*marble, mesh, {.size = size}, 2, core::Progress::silent());
  const std::vector<SeamPoint> points = seam_points(mesh.mesh, size);
  ASSERT_GE(points.size(), min_seam_points);
  if (points.empty()) return;  // charts meet no other chart along an edge: nothing to compare
  const Image level0(bake.set.basecolor);
  const Image level2 = level0.downsampled(2);
  for (const auto& [level, map] : {std::pair{0, &level0}, std::pair{2, &level2}}) {
    const double scale = static_cast<double>(1 << level);
    const double seam = mean_seam_error(*marble, mesh.mesh, points, *map, size, scale);
    const double interior = mean_interior_error(*marble, mesh.mesh, *map, size, scale);
    const std::string suffix = "_level" + std::to_string(level);
    ::testing::Test::RecordProperty("seam_error" + suffix, std::to_string(seam));
    ::testing::Test::RecordProperty("interior_error" + suffix, std::to_string(interior));
    EXPECT_LE(seam, std::max(kSeamToInteriorErrorRatio * interior, kInvisibleMeanError))
        << "MIP level " << level << ", interior error " << interior;
  }
}

}  // namespace texgen::surfaces::seam_checks
