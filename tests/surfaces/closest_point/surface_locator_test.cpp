// SurfaceLocator against brute force over every triangle, on vertices and edges, far away,
// and with 1 and 2 threads; closest_point_on_triangle against an independent construction.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <tbb/task_arena.h>
#include <glm/geometric.hpp>

#include "texgen/core/error.hpp"
#include "texgen/surfaces/closest_point/point_triangle.hpp"
#include "texgen/surfaces/closest_point/surface_locator.hpp"
#include "texgen/surfaces/mesh/generators.hpp"

namespace texgen::surfaces {
namespace {

glm::dvec3 position(const TriMesh& mesh, TriMesh::VertexHandle vh) {
  const auto& p = mesh.point(vh);
  return {p[0], p[1], p[2]};
}

TriMesh small_torus() {
  return build_surface_mesh(make_torus(12, 8, 1.0, 0.3)).mesh;
}

/// Distance to every face, lowest face index on ties.
SurfacePoint brute_force(const SurfaceLocator& locator, const TriMesh& mesh, const glm::dvec3& p) {
  SurfacePoint best;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (const auto fh : mesh.faces()) {
    const auto v = locator.face_vertices(static_cast<std::size_t>(fh.idx()));
    const TrianglePoint tp =
        closest_point_on_triangle(p, position(mesh, TriMesh::VertexHandle(int(v[0]))),
                                  position(mesh, TriMesh::VertexHandle(int(v[1]))),
                                  position(mesh, TriMesh::VertexHandle(int(v[2]))));
    const double d2 = glm::dot(tp.point - p, tp.point - p);
    if (d2 < best_d2) {
      best_d2 = d2;
      best.face = static_cast<std::size_t>(fh.idx());
      best.barycentric = tp.barycentric;
      best.point = tp.point;
      best.distance = std::sqrt(d2);
    }
  }
  return best;
}

/// The barycentric combination of the face's corners.
glm::dvec3 reconstruct(const SurfaceLocator& locator, const TriMesh& mesh, const SurfacePoint& sp) {
  const auto v = locator.face_vertices(sp.face);
  glm::dvec3 x(0.0);
  for (int k = 0; k < 3; ++k) {
    x += sp.barycentric[k] * position(mesh, TriMesh::VertexHandle(int(v[k])));
  }
  return x;
}

void expect_valid_barycentric(const SurfacePoint& sp) {
  double sum = 0.0;
  for (const double b : sp.barycentric) {
    EXPECT_GE(b, 0.0);
    EXPECT_LE(b, 1.0);
    sum += b;
  }
  EXPECT_NEAR(sum, 1.0, 1e-15);
}

TEST(SurfaceLocator, RandomPointsMatchBruteForce) {
  const TriMesh mesh = small_torus();
  const SurfaceLocator locator(mesh);
  EXPECT_EQ(locator.triangle_count(), mesh.n_faces());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> xy(-1.6, 1.6), z(-0.6, 0.6);
  for (int i = 0; i < 2000; ++i) {
    const glm::dvec3 p(xy(rng), xy(rng), z(rng));
    const SurfacePoint got = locator.closest(p);
    const SurfacePoint want = brute_force(locator, mesh, p);
    ASSERT_NEAR(got.distance, want.distance, 1e-12) << i;
    EXPECT_EQ(got.face, want.face) << i;
    EXPECT_NEAR(glm::length(got.point - p), got.distance, 1e-12);
    expect_valid_barycentric(got);
    EXPECT_LT(glm::length(reconstruct(locator, mesh, got) - got.point), 1e-12);
  }
}

TEST(SurfaceLocator, PointsOnVerticesAndEdges) {
  const TriMesh mesh = small_torus();
  const SurfaceLocator locator(mesh);
  for (const auto vh : mesh.vertices()) {
    const glm::dvec3 p = position(mesh, vh);
    const SurfacePoint sp = locator.closest(p);
    EXPECT_EQ(sp.distance, 0.0);
    EXPECT_EQ(sp.point, p);
    const auto v = locator.face_vertices(sp.face);
    const auto k = std::find(v.begin(), v.end(), static_cast<std::size_t>(vh.idx())) - v.begin();
    ASSERT_LT(k, 3);
    EXPECT_EQ(sp.barycentric[static_cast<std::size_t>(k)], 1.0);
  }
  for (const auto eh : mesh.edges()) {
    const auto heh = mesh.halfedge_handle(eh, 0);
    const glm::dvec3 a = position(mesh, mesh.from_vertex_handle(heh));
    const glm::dvec3 b = position(mesh, mesh.to_vertex_handle(heh));
    for (const double t : {0.5, 0.25, 1.0 / 3.0}) {
      const glm::dvec3 p = a + t * (b - a);
      const SurfacePoint sp = locator.closest(p);
      EXPECT_LT(sp.distance, 1e-15);
      const int f0 = mesh.face_handle(heh).idx();
      const int f1 = mesh.face_handle(mesh.opposite_halfedge_handle(heh)).idx();
      EXPECT_TRUE(static_cast<int>(sp.face) == f0 || static_cast<int>(sp.face) == f1);
      expect_valid_barycentric(sp);
    }
  }
}

TEST(SurfaceLocator, FarPointsMatchBruteForce) {
  const TriMesh mesh = small_torus();
  const SurfaceLocator locator(mesh);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> gauss;
  for (int i = 0; i < 200; ++i) {
    const glm::dvec3 dir = glm::normalize(glm::dvec3(gauss(rng), gauss(rng), gauss(rng)));
    for (const double r : {10.0, 1e3, 1e6}) {
      const glm::dvec3 p = r * dir;
      const SurfacePoint got = locator.closest(p);
      const SurfacePoint want = brute_force(locator, mesh, p);
      EXPECT_NEAR(got.distance, want.distance, 1e-12 * r);
      EXPECT_EQ(got.face, want.face);
    }
  }
  // On the axis of the torus every point of the inner equator is equally far in exact
  // arithmetic; whatever rounding decides, the answer is the brute force's.
  const glm::dvec3 axis(0.0, 0.0, 5.0);
  EXPECT_EQ(locator.closest(axis).face, brute_force(locator, mesh, axis).face);
}

TEST(SurfaceLocator, BatchIsIdenticalForOneAndTwoThreads) {
  const TriMesh mesh = small_torus();
  const SurfaceLocator locator(mesh);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::vector<glm::dvec3> points(5000);
  for (auto& p : points) p = glm::dvec3(u(rng), u(rng), u(rng));
  std::vector<SurfacePoint> one(points.size()), two(points.size());
  tbb::task_arena(1).execute([&] { locator.closest(points, one); });
  tbb::task_arena(2).execute([&] { locator.closest(points, two); });
  for (std::size_t i = 0; i < points.size(); ++i) {
    const SurfacePoint single = locator.closest(points[i]);
    ASSERT_EQ(one[i].face, two[i].face);
    ASSERT_EQ(one[i].face, single.face);
    ASSERT_EQ(std::memcmp(&one[i].point, &two[i].point, sizeof(glm::dvec3)), 0);
    ASSERT_EQ(one[i].barycentric, two[i].barycentric);
    ASSERT_EQ(one[i].distance, two[i].distance);
  }
}

TEST(SurfaceLocator, RefusesBadInput) {
  EXPECT_THROW(SurfaceLocator{TriMesh{}}, core::Error);
  const TriMesh mesh = small_torus();
  const SurfaceLocator locator(mesh);
  std::vector<glm::dvec3> points(3, glm::dvec3(0.0));
  std::vector<SurfacePoint> out(2);
  EXPECT_THROW(locator.closest(points, out), core::Error);
  EXPECT_THROW(locator.closest(glm::dvec3(std::nan(""), 0.0, 0.0)), core::Error);
  EXPECT_THROW(locator.face_vertices(mesh.n_faces()), core::Error);
}

TEST(SurfaceLocator, SkipsDeletedFaces) {
  TriMesh mesh = small_torus();
  const auto gone = TriMesh::FaceHandle(0);
  glm::dvec3 centre(0.0);
  for (const auto vh : mesh.fv_range(gone)) centre += position(mesh, vh) / 3.0;
  mesh.delete_face(gone, false);
  const SurfaceLocator locator(mesh);
  EXPECT_EQ(locator.triangle_count(), mesh.n_faces() - 1);
  EXPECT_NE(locator.closest(centre).face, 0u);
  EXPECT_THROW(locator.face_vertices(0), core::Error);
}

/// Independent closest point: the plane projection when it falls inside, else the best of
/// the three segments.
glm::dvec3 reference_closest(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                             const glm::dvec3& c) {
  const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
  const glm::dvec3 q = p - glm::dot(p - a, n) * n;
  const auto side = [&](const glm::dvec3& x, const glm::dvec3& y) {
    return glm::dot(glm::cross(y - x, q - x), n);
  };
  if (side(a, b) >= 0.0 && side(b, c) >= 0.0 && side(c, a) >= 0.0) return q;
  glm::dvec3 best(0.0);
  double best_d = std::numeric_limits<double>::infinity();
  for (const auto& [x, y] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
    const double t = std::clamp(glm::dot(p - x, y - x) / glm::dot(y - x, y - x), 0.0, 1.0);
    const glm::dvec3 s = x + t * (y - x);
    if (glm::length(s - p) < best_d) {
      best_d = glm::length(s - p);
      best = s;
    }
  }
  return best;
}

TEST(LocatorPointTriangle, MatchesIndependentConstruction) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const glm::dvec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)),
        c(u(rng), u(rng), u(rng));
    const glm::dvec3 p(2.0 * u(rng), 2.0 * u(rng), 2.0 * u(rng));
    const TrianglePoint tp = closest_point_on_triangle(p, a, b, c);
    const glm::dvec3 want = reference_closest(p, a, b, c);
    ASSERT_NEAR(glm::length(tp.point - p), glm::length(want - p), 1e-12) << i;
    const glm::dvec3 mix = tp.barycentric[0] * a + tp.barycentric[1] * b + tp.barycentric[2] * c;
    ASSERT_LT(glm::length(mix - tp.point), 1e-12);
    for (const double w : tp.barycentric) ASSERT_GE(w, 0.0);
  }
}

TEST(LocatorPointTriangle, DegenerateTriangles) {
  const glm::dvec3 a(0.0), b(1.0, 0.0, 0.0), c(2.0, 0.0, 0.0);
  // Collinear corners: the segment a-c.
  TrianglePoint tp = closest_point_on_triangle(glm::dvec3(1.5, 1.0, 0.0), a, b, c);
  EXPECT_NEAR(glm::length(tp.point - glm::dvec3(1.5, 0.0, 0.0)), 0.0, 1e-15);
  // Two corners on one point, and all three.
  tp = closest_point_on_triangle(glm::dvec3(0.5, 1.0, 0.0), a, a, b);
  EXPECT_NEAR(glm::length(tp.point - glm::dvec3(0.5, 0.0, 0.0)), 0.0, 1e-15);
  tp = closest_point_on_triangle(glm::dvec3(0.5, 1.0, 0.0), b, b, b);
  EXPECT_EQ(tp.point, b);
  for (const double w : tp.barycentric) EXPECT_TRUE(std::isfinite(w));
}

}  // namespace
}  // namespace texgen::surfaces
