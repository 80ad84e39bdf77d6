#include "texgen/surfaces/direction_field/direction_field.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <deque>
#include <numbers>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "direction_field/vertex_geometry.hpp"
#include "texgen/core/error.hpp"
#include "texgen/surfaces/direction_field/tangent_transport.hpp"

namespace texgen::surfaces {
namespace {

using Complex = std::complex<double>;
constexpr double kPi = std::numbers::pi;

double wrap_angle(double a) {
  return std::remainder(a, 2.0 * kPi);
}

void check_options(const DirectionFieldOptions& o) {
  const char* subject = "direction field";
  if (o.symmetry != 1 && o.symmetry != 2 && o.symmetry != 4 && o.symmetry != 6)
    throw core::Error(subject, "symmetry " + std::to_string(o.symmetry) + " is not 1, 2, 4 or 6");
  if (!(o.smoothing > 0.0 && o.smoothing <= 10.0))
    throw core::Error(subject, "smoothing must be in (0, 10] (a fraction of the diagonal)");
  const double len = glm::length(o.axis);
  if (!(len > 0.0) || !std::isfinite(len))
    throw core::Error(subject, "the axis must be a finite, non-zero vector");
}

double bounding_diagonal(const TriMesh& mesh, const detail::FieldVertices& vertices) {
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (const TriMesh::VertexHandle v : mesh.vertices()) {
    if (!vertices.active[static_cast<std::size_t>(v.idx())]) continue;
    const TriMesh::Point& p = mesh.point(v);
    lo = glm::min(lo, glm::dvec3(p[0], p[1], p[2]));
    hi = glm::max(hi, glm::dvec3(p[0], p[1], p[2]));
  }
  return glm::length(hi - lo);
}

/// Guide (unit, raised to the solve's symmetry) and confidence in [0, 1] per vertex.
struct Guide {
  std::vector<Complex> target;
  std::vector<double> confidence;
};

Guide axis_guide(const detail::FieldVertices& v, glm::dvec3 axis, int symmetry) {
  axis = glm::normalize(axis);
  Guide g{std::vector<Complex>(v.normal.size(), 0.0), std::vector<double>(v.normal.size(), 0.0)};
  for (std::size_t i = 0; i < v.normal.size(); ++i) {
    if (!v.active[i]) continue;
    const glm::dvec3 t = axis - v.normal[i] * glm::dot(axis, v.normal[i]);
    const double len2 = glm::dot(t, t);
    if (len2 < 1e-24) continue;
    g.target[i] =
        std::polar(1.0, symmetry * std::atan2(glm::dot(t, v.e2[i]), glm::dot(t, v.e1[i])));
    g.confidence[i] = len2;
  }
  return g;
}

/// Least principal curvature directions; empty target when the surface is umbilic
/// everywhere (a plane, a sphere).
Guide curvature_guide(const TriMesh& mesh, const detail::FieldVertices& v, int symmetry,
                      double diagonal) {
  const detail::VertexCurvature curvature = detail::vertex_curvature(mesh, v);
  const std::vector<Complex>& w = curvature.anisotropy;
  std::vector<double> magnitude, bending;
  for (std::size_t i = 0; i < w.size(); ++i)
    if (v.active[i]) {
      magnitude.push_back(std::abs(w[i]));
      bending.push_back(std::abs(curvature.mean[i]));
    }
  Guide g{std::vector<Complex>(w.size(), 0.0), std::vector<double>(w.size(), 0.0)};
  if (magnitude.empty()) return g;
  std::nth_element(magnitude.begin(), magnitude.begin() + magnitude.size() / 2, magnitude.end());
  const double median = magnitude[magnitude.size() / 2];
  const double largest = *std::max_element(magnitude.begin(), magnitude.end());
  std::nth_element(bending.begin(), bending.begin() + bending.size() / 2, bending.end());
  // Umbilic: the typical anisotropy is below a tenth of the typical mean curvature (a
  // sphere's discretisation noise) or below a millionth of a mesh-sized sphere's (a plane).
  if (!(median > 0.1 * bending[bending.size() / 2]) || !(largest * diagonal > 1e-6)) return {};
  const double scale = std::max(median, 1e-3 * largest);
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double m = std::abs(w[i]);
    if (!v.active[i] || m <= 0.0) continue;
    // e^{2iθ_min} = -e^{2iθ_max}; raised from 2-fold to the solve's symmetry.
    g.target[i] = std::pow(-w[i] / m, symmetry / 2.0);
    g.confidence[i] = m * m / (m * m + scale * scale);
  }
  return g;
}

std::vector<Complex> solve_field(const detail::FieldVertices& v,
                                 const std::vector<detail::FieldEdge>& edges, const Guide& guide,
                                 int symmetry, double mu) {
  const auto n = static_cast<Eigen::Index>(v.normal.size());
  std::vector<Eigen::Triplet<Complex>> entries;
  std::vector<double> diagonal(v.normal.size(), 0.0);
  Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(n);
  for (const detail::FieldEdge& e : edges) {
    const Complex r = std::polar(e.weight, symmetry * e.angle);
    entries.emplace_back(e.i, e.j, -r);
    entries.emplace_back(e.j, e.i, -std::conj(r));
    diagonal[static_cast<std::size_t>(e.i)] += e.weight;
    diagonal[static_cast<std::size_t>(e.j)] += e.weight;
  }
  double mean_area = 0.0;
  for (double a : v.area) mean_area += a;
  mean_area /= static_cast<double>(std::max<std::size_t>(v.area.size(), 1));
  for (std::size_t i = 0; i < v.normal.size(); ++i) {
    const double pull = mu * v.area[i] * guide.confidence[i];
    // A tiny pull towards zero keeps components without any guide solvable.
    const double d = diagonal[i] + pull + 1e-9 * mu * mean_area + (v.active[i] ? 0.0 : 1.0);
    entries.emplace_back(static_cast<int>(i), static_cast<int>(i), Complex(d, 0.0));
    rhs(static_cast<Eigen::Index>(i)) = pull * guide.target[i];
  }
  Eigen::SparseMatrix<Complex> a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<Complex>> solver(a);
  if (solver.info() != Eigen::Success)
    throw core::Error("direction field", "the smoothness system could not be factorised");
  const Eigen::VectorXcd z = solver.solve(rhs);
  return {z.data(), z.data() + z.size()};
}

/// Rotates tangent `d` at a vertex with normal `n` by `angle`.
glm::dvec3 rotate_in_plane(const glm::dvec3& d, const glm::dvec3& n, double angle) {
  return d * std::cos(angle) + glm::cross(n, d) * std::sin(angle);
}

/// Breadth-first over the edges: each vertex takes the representative (of its N, or of the
/// two orientations of a line) closest to its parent's, carried along the edge.
void comb(const TriMesh& mesh, const detail::FieldVertices& v, int choices,
          std::vector<glm::dvec3>& direction) {
  std::vector<bool> seen(direction.size(), false);
  for (std::size_t start = 0; start < direction.size(); ++start) {
    if (seen[start] || !v.active[start]) continue;
    seen[start] = true;
    std::deque<std::size_t> queue{start};
    while (!queue.empty()) {
      const std::size_t i = queue.front();
      queue.pop_front();
      for (const TriMesh::VertexHandle nb :
           mesh.vv_range(TriMesh::VertexHandle(static_cast<int>(i)))) {
        const auto j = static_cast<std::size_t>(nb.idx());
        if (seen[j] || !v.active[j]) continue;
        seen[j] = true;
        const glm::dvec3 parent = transport_tangent(direction[i], v.normal[i], v.normal[j]);
        glm::dvec3 best = direction[j];
        double best_dot = -2.0;
        for (int k = 0; k < choices; ++k) {
          const glm::dvec3 c = rotate_in_plane(direction[j], v.normal[j], 2.0 * kPi * k / choices);
          if (glm::dot(c, parent) > best_dot) {
            best_dot = glm::dot(c, parent);
            best = c;
          }
        }
        direction[j] = best;
        queue.push_back(j);
      }
    }
  }
}

}  // namespace

DirectionGuide parse_direction_guide(const std::string& name) {
  if (name == "axis") return DirectionGuide::axis;
  if (name == "curvature") return DirectionGuide::curvature;
  throw core::Error("direction guide '" + name + "'", "not one of: axis, curvature");
}

const char* direction_guide_name(DirectionGuide guide) {
  return guide == DirectionGuide::axis ? "axis" : "curvature";
}

nlohmann::json DirectionField::to_json() const {
  return {{"symmetry", symmetry},
          {"guide", direction_guide_name(guide)},
          {"guided_vertices", guided_vertices},
          {"fell_back_to_axis", fell_back_to_axis},
          {"singular_faces", singular_faces},
          {"index_sum", index_sum},
          {"roughness", roughness}};
}

DirectionField build_direction_field(const TriMesh& mesh, const DirectionFieldOptions& options) {
  check_options(options);
  const detail::FieldVertices v = detail::field_vertices(mesh);
  if (std::none_of(v.active.begin(), v.active.end(), [](bool a) { return a; }))
    throw core::Error("direction field", "the mesh has no faces");
  const std::vector<detail::FieldEdge> edges = detail::field_edges(mesh, v);
  const double diagonal = bounding_diagonal(mesh, v);

  DirectionField field;
  field.symmetry = options.symmetry;
  field.guide = options.guide;
  // A line guide (curvature) cannot orient a 1-fold field: solve it as 2-fold, then orient
  // the lines by combing.
  const int solve_symmetry =
      options.guide == DirectionGuide::curvature && options.symmetry == 1 ? 2 : options.symmetry;
  Guide guide;
  if (options.guide == DirectionGuide::curvature)
    guide = curvature_guide(mesh, v, solve_symmetry, diagonal);
  if (guide.target.empty() || options.guide == DirectionGuide::axis) {
    field.fell_back_to_axis = options.guide != DirectionGuide::axis;
    guide =
        axis_guide(v, field.fell_back_to_axis ? glm::dvec3(0, 1, 0) : options.axis, solve_symmetry);
  }
  for (std::size_t i = 0; i < v.normal.size(); ++i)
    if (guide.confidence[i] > 0.5) ++field.guided_vertices;

  const double mu = 1.0 / std::pow(options.smoothing * std::max(diagonal, 1e-300), 2.0);
  std::vector<Complex> z = solve_field(v, edges, guide, solve_symmetry, mu);
  for (Complex& c : z) c = std::abs(c) > 0.0 ? c / std::abs(c) : Complex(1.0, 0.0);

  field.direction.assign(v.normal.size(), glm::dvec3(0.0));
  for (std::size_t i = 0; i < z.size(); ++i) {
    if (!v.active[i]) continue;
    const double theta = std::arg(z[i]) / solve_symmetry;
    field.direction[i] = v.e1[i] * std::cos(theta) + v.e2[i] * std::sin(theta);
  }
  comb(mesh, v, solve_symmetry, field.direction);

  double rough = 0.0;
  for (const detail::FieldEdge& e : edges)
    rough +=
        std::norm(z[static_cast<std::size_t>(e.i)] -
                  std::polar(1.0, solve_symmetry * e.angle) * z[static_cast<std::size_t>(e.j)]) /
        4.0;
  field.roughness = edges.empty() ? 0.0 : rough / static_cast<double>(edges.size());

  // Index per face: the field's turning around the face, less the frames' own holonomy.
  long total = 0;
  for (const TriMesh::FaceHandle f : mesh.faces()) {
    if (mesh.status(f).deleted()) continue;
    double turn = 0.0, holonomy = 0.0;
    for (const TriMesh::HalfedgeHandle h : mesh.fh_range(f)) {
      const auto a = static_cast<std::size_t>(mesh.from_vertex_handle(h).idx());
      const auto b = static_cast<std::size_t>(mesh.to_vertex_handle(h).idx());
      const glm::dvec3 carried = transport_tangent(v.e1[b], v.normal[b], v.normal[a]);
      const double psi = std::atan2(glm::dot(carried, v.e2[a]), glm::dot(carried, v.e1[a]));
      turn += std::arg(std::polar(1.0, solve_symmetry * psi) * z[b] * std::conj(z[a]));
      holonomy += psi;
    }
    const long index = std::lround((turn - solve_symmetry * wrap_angle(holonomy)) / (2.0 * kPi));
    if (index != 0) ++field.singular_faces;
    total += index;
  }
  field.index_sum = static_cast<double>(total) / solve_symmetry;
  return field;
}

}  // namespace texgen::surfaces
