// Reaction-diffusion on meshes against linear theory and against itself: the dominant
// spherical-harmonic degree on a sphere, the spot count under refinement, the local
// wavelength on an irregular (graded, jittered) mesh and on a mesh of obtuse triangles.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "pattern_measures.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/surfaces/mesh/generators.hpp"
#include "texgen/surfaces/reaction_diffusion/mesh.hpp"
#include "texgen/surfaces/reaction_diffusion/simulate.hpp"
#include "texgen/surfaces/reaction_diffusion/system.hpp"

namespace texgen::surfaces::rd {
namespace {

using testing::dirichlet_wavelength;
using testing::sphere_degree_energy;

MeshPattern spots_on_sphere(double domain, double edges_per_wavelength) {
  const System system =
      make_system("spots", {{"domain", domain}, {"edges_per_wavelength", edges_per_wavelength}}, 3);
  return grow_on_mesh(build_surface_mesh(make_uv_sphere(32, 64)), system, 0,
                      core::Progress::silent());
}

TEST(RdMeshAccuracy, SphereShowsThePredictedHarmonicDegree) {
  // Spheres of radius 10, 13 and 17 pattern units: linear theory's degree (the l whose
  // l(l+1)/R² grows fastest) against the degree holding most of the pattern's energy.
  for (const double domain : {20.0, 26.0, 34.0}) {
    const MeshPattern grown = spots_on_sphere(domain, 10.0);
    ASSERT_TRUE(grown.pattern.stages.at(0).steady);
    const double radius = 0.5 * domain;  // the unit sphere's extent, 2, spans `domain`
    const int predicted =
        dominant_sphere_degree(grown.pattern.stability, make_system("spots", {}, 0).first, radius);
    const std::vector<double> values(grown.pattern.t.begin(), grown.pattern.t.end());
    const std::vector<double> energy =
        sphere_degree_energy(grown.simulation, values, 2 * predicted + 4);
    const auto measured =
        static_cast<int>(std::max_element(energy.begin() + 1, energy.end()) - energy.begin());
    RecordProperty("degree_" + std::to_string(static_cast<int>(domain)),
                   std::to_string(predicted) + " predicted, " + std::to_string(measured));
    EXPECT_LE(std::abs(measured - predicted), 1) << "domain " << domain;
  }
}

TEST(RdMeshAccuracy, SpotCountConvergesUnderRefinement) {
  // A sphere of ~44 predicted spots at 5, 7 and 10 edges per wavelength: coarse meshes
  // shorten the wavelength (more spots); the count approaches the prediction.
  double previous_error = HUGE_VAL;
  for (const double epw : {5.0, 7.0, 10.0}) {
    const MeshPattern grown = spots_on_sphere(40.0, epw);
    ASSERT_TRUE(grown.pattern.stages.at(0).steady) << epw;
    const double predicted = predicted_spot_count(grown);
    const double error = std::abs(count_mesh_regions(grown, 0.5f) - predicted) / predicted;
    RecordProperty("count_error_" + std::to_string(static_cast<int>(epw)), std::to_string(error));
    EXPECT_LT(error, previous_error) << epw << " edges per wavelength";
    previous_error = error;
  }
  EXPECT_LT(previous_error, 0.05);
}

/// The unit square as `quads`² quads (two triangles each), each vertex moved by `map`.
TriMesh mapped_square(std::size_t quads,
                      const std::function<glm::dvec3(glm::dvec3, std::size_t)>& map) {
  RawMesh raw = make_unit_square(quads);
  for (std::size_t i = 0; i < raw.positions.size(); ++i)
    raw.positions[i] = map(raw.positions[i], i);
  return build_surface_mesh(raw).mesh;
}

/// Turk's spots grown on a mesh as it is (no remeshing), `domain` pattern units per unit.
struct DirectGrowth {
  LaplacianReport report;  // first: the operator's initialiser fills it
  DiffusionOperator op;
  std::vector<Eigen::Vector3d> positions;  ///< pattern units
  GrownPattern grown;
  DirectGrowth(const TriMesh& mesh, double domain)
      : op(mesh_diffusion_operator(mesh, domain, &report)),
        positions(pattern_positions(mesh, domain)),
        grown(grow_pattern(make_system("spots", {{"domain", domain}}, 7), op, positions, 0,
                           core::Progress::silent())) {}
};

TEST(RdMeshAccuracy, LocalWavelengthIsEvenOnAGradedJitteredMesh) {
  // Three times denser on the left than on the right (x ↦ (x + x²) / 2) and every interior
  // vertex jittered by up to 0.3 of its spacing: a Laplacian that ignored the geometry
  // would grow a finer pattern where the mesh is finer. The wavelength over three columns
  // across the grading (each 3 × 9 wavelengths: smaller blocks measure the spots' random
  // placement more than the mesh) must vary by < 10 %.
  const double domain = 90.0;
  const std::size_t quads = 90;
  const TriMesh mesh = mapped_square(quads, [&](glm::dvec3 p, std::size_t i) {
    const double h = 1.0 / static_cast<double>(quads);
    if (p.x > 0.0 && p.x < 1.0 && p.y > 0.0 && p.y < 1.0) {
      p.x += 0.3 * h * (2.0 * unit_hash(11, 2 * i) - 1.0);
      p.y += 0.3 * h * (2.0 * unit_hash(11, 2 * i + 1) - 1.0);
    }
    p.x = 0.5 * (p.x + p.x * p.x);
    return p;
  });
  const DirectGrowth run(mesh, domain);
  ASSERT_TRUE(run.grown.stages.at(0).steady);
  std::vector<double> wavelength;
  // Columns of a third of the square (pattern units: the mesh spans [0, domain]²).
  for (int column = 0; column < 3; ++column) {
    wavelength.push_back(dirichlet_wavelength(
        run.op, run.positions, run.grown.t,
        [&](const Eigen::Vector3d& c) { return std::floor(c.x() * 3 / domain) == column; }));
  }
  const auto [lo, hi] = std::minmax_element(wavelength.begin(), wavelength.end());
  double mean = 0.0;
  for (double w : wavelength) mean += w / static_cast<double>(wavelength.size());
  RecordProperty("wavelength_spread", std::to_string((*hi - *lo) / mean));
  EXPECT_LT((*hi - *lo) / mean, 0.10) << *lo << " to " << *hi;
}

TEST(RdMeshAccuracy, AMeshOfObtuseTrianglesConverges) {
  // Sheared by 1.2: every triangle has an angle above 90° and every interior edge a negative
  // cotan weight until the intrinsic flips fix it. The pattern must settle, with the scale it
  // has on the same domain meshed by right triangles.
  const double domain = 60.0;
  const TriMesh sheared = mapped_square(70, [](glm::dvec3 p, std::size_t) {
    p.x += 1.2 * p.y;
    return p;
  });
  const TriMesh regular = mapped_square(70, [](glm::dvec3 p, std::size_t) { return p; });
  const DirectGrowth on_sheared(sheared, domain), on_regular(regular, domain);
  EXPECT_GT(on_sheared.report.negative_weights_before, 1000u);
  EXPECT_GE(on_sheared.report.flips, on_sheared.report.negative_weights_before);
  const StepReport& stage = on_sheared.grown.stages.at(0);
  EXPECT_TRUE(stage.steady) << stage.residual;
  EXPECT_EQ(stage.recoveries, 0);
  const auto everywhere = [](const Eigen::Vector3d&) { return true; };
  const double sheared_wavelength =
      dirichlet_wavelength(on_sheared.op, on_sheared.positions, on_sheared.grown.t, everywhere);
  const double regular_wavelength =
      dirichlet_wavelength(on_regular.op, on_regular.positions, on_regular.grown.t, everywhere);
  RecordProperty("wavelength_ratio", std::to_string(sheared_wavelength / regular_wavelength));
  EXPECT_NEAR(sheared_wavelength / regular_wavelength, 1.0, 0.05);
}

}  // namespace
}  // namespace texgen::surfaces::rd
