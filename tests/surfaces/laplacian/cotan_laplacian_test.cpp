#include "texgen/surfaces/laplacian/cotan_laplacian.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <Eigen/SparseCore>
#include <nlohmann/json.hpp>

#include "laplacian/laplacian_test_meshes.hpp"
#include "texgen/core/error.hpp"

namespace texgen::surfaces {
namespace {

using testing::eigen_residual;
using testing::make_grid;
using testing::make_icosphere;
using testing::make_sheared_grid;
using testing::surface_area;
using testing::vertex_function;

bool all_finite(const CotanLaplacian& lap) {
  for (Eigen::Index k = 0; k < lap.stiffness.outerSize(); ++k) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(lap.stiffness, k); it; ++it) {
      if (!std::isfinite(it.value())) return false;
    }
  }
  return lap.mass.allFinite();
}

/// Symmetric (exactly), rows summing to 0 (relative to the largest entry), mass = area.
void expect_consistent(const TriMesh& mesh, const CotanLaplacian& lap) {
  const auto n = static_cast<Eigen::Index>(mesh.n_vertices());
  ASSERT_EQ(lap.stiffness.rows(), n);
  ASSERT_EQ(lap.stiffness.cols(), n);
  ASSERT_EQ(lap.mass.size(), n);
  EXPECT_TRUE(all_finite(lap));
  const Eigen::SparseMatrix<double> transposed = lap.stiffness.transpose();
  EXPECT_EQ((lap.stiffness - transposed).norm(), 0.0);
  const double largest = lap.stiffness.coeffs().cwiseAbs().maxCoeff();
  const Eigen::VectorXd rows = lap.stiffness * Eigen::VectorXd::Ones(n);
  EXPECT_LT(rows.cwiseAbs().maxCoeff(), 1e-12 * largest);
  EXPECT_NEAR(lap.mass.sum(), surface_area(mesh), 1e-12 * surface_area(mesh));
  EXPECT_GE(lap.mass.minCoeff(), 0.0);
  // Negative semi-definite: the diagonal is <= 0 and a few quadratic forms are <= 0.
  for (Eigen::Index i = 0; i < n; ++i) EXPECT_LE(lap.stiffness.coeff(i, i), 0.0);
  const Eigen::VectorXd f =
      vertex_function(mesh, [](double x, double y, double z) { return std::sin(3 * x) + y * z; });
  EXPECT_LE(f.dot(lap.stiffness * f), 0.0);
}

TEST(CotanLaplacianTest, FlatSquareIsSymmetricRowsSumToZeroMassIsArea) {
  const TriMesh mesh = make_grid(12, 0.3);
  for (const bool flips : {false, true}) {
    const CotanLaplacian lap = build_cotan_laplacian(mesh, {.intrinsic_delaunay = flips});
    expect_consistent(mesh, lap);
    EXPECT_NEAR(lap.mass.sum(), 1.0, 1e-12);
    EXPECT_EQ(lap.report.vertices, 169u);
    EXPECT_EQ(lap.report.faces, 288u);
    EXPECT_EQ(lap.report.boundary_edges, 48u);
    EXPECT_EQ(lap.report.isolated_vertices, 0u);
  }
}

TEST(CotanLaplacianTest, SphereIsSymmetricRowsSumToZeroMassIsArea) {
  for (const double jitter : {0.0, 0.35}) {
    const TriMesh mesh = make_icosphere(3, jitter);
    for (const bool flips : {false, true}) {
      const CotanLaplacian lap = build_cotan_laplacian(mesh, {.intrinsic_delaunay = flips});
      expect_consistent(mesh, lap);
      EXPECT_EQ(lap.report.boundary_edges, 0u);
      EXPECT_EQ(lap.report.edges, mesh.n_edges());
    }
  }
}

TEST(CotanLaplacianTest, LinearFunctionsAreHarmonicOnAJitteredGrid) {
  const TriMesh mesh = make_grid(16, 0.3);
  for (const auto fh : mesh.faces()) {
    ASSERT_GT(const_cast<TriMesh&>(mesh).calc_face_normal(fh)[2], 0.0) << "jitter folded a face";
  }
  const Eigen::VectorXd f =
      vertex_function(mesh, [](double x, double y, double) { return 2.0 * x - 3.0 * y + 1.0; });
  for (const bool flips : {false, true}) {
    const CotanLaplacian lap = build_cotan_laplacian(mesh, {.intrinsic_delaunay = flips});
    const Eigen::VectorXd lf = lap.stiffness * f;
    double worst = 0.0;
    for (const auto vh : mesh.vertices()) {
      if (!mesh.is_boundary(vh)) worst = std::max(worst, std::abs(lf[vh.idx()]));
    }
    std::printf("[ linear precision ] flips %zu (negative before %zu): max |L f| = %.3g\n",
                lap.report.flips, lap.report.negative_weights_before, worst);
    EXPECT_LT(worst, 1e-9);
    if (flips) {
      EXPECT_EQ(lap.report.negative_weights_after, 0u);
    }
  }
}

TEST(CotanLaplacianTest, IcosphereSphericalHarmonicsAreEigenfunctions) {
  const TriMesh mesh = make_icosphere(4);
  ASSERT_GE(mesh.n_vertices(), 2500u);
  const CotanLaplacian lap = build_cotan_laplacian(mesh);
  const Eigen::VectorXd fz = vertex_function(mesh, [](double, double, double z) { return z; });
  const Eigen::VectorXd xy =
      vertex_function(mesh, [](double x, double y, double) { return x * y; });
  const Eigen::VectorXd q = vertex_function(
      mesh, [](double x, double y, double z) { return 3.0 * z * z - (x * x + y * y + z * z); });
  const double e1 = eigen_residual(lap, fz, -2.0);
  const double e2 = eigen_residual(lap, xy, -6.0);
  const double e2b = eigen_residual(lap, q, -6.0);
  std::printf("[ icosphere V=%zu ] l=1 z: %.4f, l=2 xy: %.4f, l=2 3z^2-1: %.4f (relative M-norm)\n",
              mesh.n_vertices(), e1, e2, e2b);
  EXPECT_LT(e1, 0.03);
  EXPECT_LT(e2, 0.03);
  EXPECT_LT(e2b, 0.03);
  EXPECT_EQ(lap.report.negative_weights_before, 0u);
  EXPECT_EQ(lap.report.flips, 0u);
}

TEST(CotanLaplacianTest, ShearedGridFlipsToTheDelaunayTriangulation) {
  const TriMesh bad = make_sheared_grid(10, true);
  const TriMesh good = make_sheared_grid(10, false);
  const CotanLaplacian plain = build_cotan_laplacian(bad, {.intrinsic_delaunay = false});
  const CotanLaplacian flipped = build_cotan_laplacian(bad);
  const CotanLaplacian reference = build_cotan_laplacian(good, {.intrinsic_delaunay = false});
  std::printf("[ sheared grid ] negative before %zu, flips %zu, after %zu, min weight %.4f\n",
              flipped.report.negative_weights_before, flipped.report.flips,
              flipped.report.negative_weights_after, flipped.report.min_weight_after);
  EXPECT_EQ(plain.report.negative_weights_before, 100u);  // every long diagonal
  EXPECT_EQ(plain.report.negative_weights_after, 100u);
  EXPECT_EQ(flipped.report.negative_weights_before, 100u);
  EXPECT_EQ(flipped.report.flips, 100u);
  EXPECT_EQ(flipped.report.negative_weights_after, 0u);
  EXPECT_FALSE(flipped.report.flip_cap_reached);
  EXPECT_EQ(reference.report.negative_weights_before, 0u);
  // Flat: the intrinsic Delaunay triangulation is the (unique) Delaunay triangulation.
  EXPECT_LT((flipped.stiffness - reference.stiffness).norm(), 1e-12 * reference.stiffness.norm());
  EXPECT_LT((flipped.mass - reference.mass).norm(), 1e-14);
  expect_consistent(bad, flipped);
}

TEST(CotanLaplacianTest, JitteredSphereFlipsAwayNegativeWeightsAndStaysAccurate) {
  // Tangential jitter of 0.28 edge lengths: ~700 obtuse triangles, none folded.
  TriMesh mesh = make_icosphere(4, 0.28);
  ASSERT_EQ(testing::folded_faces(mesh), 0);
  const CotanLaplacian plain = build_cotan_laplacian(mesh, {.intrinsic_delaunay = false});
  const CotanLaplacian flipped = build_cotan_laplacian(mesh);
  const Eigen::VectorXd fz = vertex_function(mesh, [](double, double, double z) { return z; });
  const Eigen::VectorXd xy =
      vertex_function(mesh, [](double x, double y, double) { return x * y; });
  const double plain1 = eigen_residual(plain, fz, -2.0), flip1 = eigen_residual(flipped, fz, -2.0);
  const double plain2 = eigen_residual(plain, xy, -6.0), flip2 = eigen_residual(flipped, xy, -6.0);
  const double weak_plain = testing::screened_poisson_error(plain, fz, -2.0),
               weak_flip = testing::screened_poisson_error(flipped, fz, -2.0);
  std::printf(
      "[ jittered sphere V=%zu ] negative before %zu, flips %zu, after %zu, min weight %.4g\n"
      "  residual l=1 plain %.4f flipped %.4f; l=2 plain %.4f flipped %.4f; "
      "screened Poisson l=1 plain %.2e flipped %.2e\n",
      mesh.n_vertices(), flipped.report.negative_weights_before, flipped.report.flips,
      flipped.report.negative_weights_after, flipped.report.min_weight_after, plain1, flip1, plain2,
      flip2, weak_plain, weak_flip);
  EXPECT_GT(flipped.report.negative_weights_before, 0u);
  EXPECT_GT(flipped.report.flips, 0u);
  EXPECT_EQ(flipped.report.negative_weights_after, 0u);
  EXPECT_GE(flipped.report.min_weight_after, 0.0);
  EXPECT_FALSE(flipped.report.flip_cap_reached);
  EXPECT_EQ(plain.report.negative_weights_after, plain.report.negative_weights_before);
  EXPECT_LT(flip1, 0.05);
  EXPECT_LT(flip2, 0.08);
  EXPECT_LE(flip1, plain1);
  EXPECT_LE(flip2, plain2);
  EXPECT_LT(weak_flip, 2e-4);
  EXPECT_LE(weak_flip, 1.05 * weak_plain);
  expect_consistent(mesh, flipped);
}

TEST(CotanLaplacianTest, DegenerateFacesAndIsolatedVerticesStayFinite) {
  // Two good triangles, a zero-area triangle on collinear vertices, one on three coincident
  // points, and an isolated vertex.
  TriMesh mesh;
  std::vector<TriMesh::VertexHandle> v;
  for (const auto& p : std::vector<OpenMesh::Vec3d>{{0, 0, 0},
                                                    {1, 0, 0},
                                                    {1, 1, 0},
                                                    {0, 1, 0},
                                                    {2, 0, 0},
                                                    {3, 0, 0},
                                                    {5, 5, 5},
                                                    {5, 5, 5},
                                                    {5, 5, 5},
                                                    {9, 9, 9}}) {
    v.push_back(mesh.add_vertex(p));
  }
  mesh.add_face(v[0], v[1], v[2]);
  mesh.add_face(v[0], v[2], v[3]);
  mesh.add_face(v[1], v[4], v[5]);  // collinear
  mesh.add_face(v[6], v[7], v[8]);  // coincident
  for (const bool flips : {false, true}) {
    const CotanLaplacian lap = build_cotan_laplacian(mesh, {.intrinsic_delaunay = flips});
    EXPECT_TRUE(all_finite(lap));
    EXPECT_EQ(lap.report.degenerate_faces, 2u);
    EXPECT_EQ(lap.report.faces, 2u);
    EXPECT_EQ(lap.report.isolated_vertices, 6u);  // 4, 5, 6, 7, 8, 9
    EXPECT_NEAR(lap.mass.sum(), 1.0, 1e-14);
    EXPECT_EQ(lap.mass[9], 0.0);
    EXPECT_EQ(lap.stiffness.col(9).nonZeros(), 0);
    const Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(10, 0.0, 1.0);
    const Eigen::VectorXd lu = apply_laplacian(lap, u);
    EXPECT_TRUE(lu.allFinite());
    EXPECT_EQ(lu[9], 0.0);
    EXPECT_EQ(inverse_mass(lap)[6], 0.0);
  }
  EXPECT_THROW(apply_laplacian(build_cotan_laplacian(mesh), Eigen::VectorXd::Zero(3)), core::Error);
}

TEST(CotanLaplacianTest, DeletedFacesAreSkippedDeletedVerticesUnderLiveFacesRefused) {
  TriMesh mesh = make_grid(4);
  const CotanLaplacian full = build_cotan_laplacian(mesh);
  mesh.delete_face(TriMesh::FaceHandle(0), false);
  const CotanLaplacian cut = build_cotan_laplacian(mesh);
  EXPECT_EQ(cut.report.faces, full.report.faces - 1);
  EXPECT_EQ(cut.report.degenerate_faces, 0u);
  EXPECT_NEAR(cut.mass.sum(), 1.0 - 1.0 / 32.0, 1e-14);
  EXPECT_TRUE(all_finite(cut));

  TriMesh broken = make_grid(4);
  broken.status(TriMesh::VertexHandle(6)).set_deleted(true);
  EXPECT_THROW(build_cotan_laplacian(broken), core::Error);
}

TEST(CotanLaplacianTest, ReportToJson) {
  const CotanLaplacian lap = build_cotan_laplacian(make_sheared_grid(3, true));
  const nlohmann::json j = lap.report;
  EXPECT_EQ(j.at("method"), "cotan_intrinsic_delaunay");
  EXPECT_EQ(j.at("flips"), 9);
  EXPECT_EQ(j.at("negative_weights_before"), 9);
  EXPECT_EQ(j.at("negative_weights_after"), 0);
  for (const char* key :
       {"vertices", "isolated_vertices", "faces", "degenerate_faces", "edges", "boundary_edges",
        "negative_boundary_weights", "min_weight_after", "flip_cap_reached"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
}

}  // namespace
}  // namespace texgen::surfaces
