// remesh_to_edge_length(): checks, the optional decimation pass, the rounds, the report.

#include "texgen/surfaces/remesh/remesh.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "remesh/operations.hpp"
#include "texgen/core/error.hpp"

namespace texgen::surfaces {

namespace {

constexpr const char* kWhat = "remesh";

std::string number(double x) {
  std::ostringstream out;
  out.precision(6);
  out << x;
  return out.str();
}

/// Vertices for `area` at edge h: equilateral triangles of area sqrt(3)/4 h^2, two per vertex.
double vertices_for_area(double area, double h) {
  return area / (std::sqrt(3.0) / 4.0 * h * h) / 2.0;
}

/// The smallest h for which vertices_for_area(area, h) <= limit.
double smallest_target(double area, double limit) {
  return std::sqrt(area / (std::sqrt(3.0) / 4.0 * 2.0 * limit));
}

void check_arguments(double target_edge, const RemeshOptions& options) {
  if (!std::isfinite(target_edge) || !(target_edge > 0.0)) {
    throw core::Error(
        kWhat, "target edge " + number(target_edge) + " must be finite and > 0 (object units)");
  }
  if (options.iterations < 1 || options.iterations > 100) {
    throw core::Error(
        kWhat, "iterations " + std::to_string(options.iterations) + " out of range [1, 100]");
  }
  if (options.max_vertices < 1) throw core::Error(kWhat, "max_vertices must be >= 1");
  if (!(options.decimate_below > 0.0 && options.decimate_below <= 1.0)) {
    throw core::Error(kWhat,
                      "decimate_below " + number(options.decimate_below) + " out of range (0, 1]");
  }
  if (!(options.boundary_tolerance >= 0.0 && options.boundary_tolerance <= 1.0)) {
    throw core::Error(
        kWhat, "boundary_tolerance " + number(options.boundary_tolerance) + " out of range [0, 1]");
  }
}

/// A compact copy of `mesh` without deleted elements or isolated vertices.
TriMesh clean_copy(const TriMesh& mesh) {
  TriMesh copy = mesh;
  for (const auto vh : copy.vertices()) {
    if (copy.is_isolated(vh)) copy.delete_vertex(vh, false);
  }
  copy.garbage_collection();
  return copy;
}

void measure_edges(const TriMesh& mesh, double h, RemeshReport& report) {
  double sum = 0.0;
  double lo = std::numeric_limits<double>::infinity();
  double hi = 0.0;
  std::size_t within = 0;
  std::size_t count = 0;
  for (const auto eh : mesh.edges()) {
    const double len = mesh.calc_edge_length(eh);
    sum += len;
    lo = std::min(lo, len);
    hi = std::max(hi, len);
    if (len >= 0.5 * h && len <= 1.5 * h) ++within;
    ++count;
  }
  report.mean_edge = count > 0 ? sum / static_cast<double>(count) : 0.0;
  report.min_edge = count > 0 ? lo : 0.0;
  report.max_edge = hi;
  report.fraction_within =
      count > 0 ? static_cast<double>(within) / static_cast<double>(count) : 0.0;
}

}  // namespace

double estimated_remesh_vertices(const TriMesh& mesh, double target_edge) {
  return vertices_for_area(remesh_detail::surface_area(mesh), target_edge);
}

RemeshResult remesh_to_edge_length(const TriMesh& mesh, double target_edge,
                                   const RemeshOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  check_arguments(target_edge, options);
  const double h = target_edge;

  RemeshResult result;
  RemeshReport& report = result.report;
  report.target_edge = h;
  TriMesh& work = result.mesh;
  work = clean_copy(mesh);
  report.input_vertices = work.n_vertices();
  report.input_faces = work.n_faces();
  if (work.n_faces() == 0) throw core::Error(kWhat, "the mesh has no faces");
  for (const auto vh : work.vertices()) {
    const auto& p = work.point(vh);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      throw core::Error(kWhat, "vertex " + std::to_string(vh.idx()) + " is not finite");
    }
  }
  const double area = remesh_detail::surface_area(work);
  if (!(area > 0.0)) throw core::Error(kWhat, "the mesh has no area");
  const double estimate = vertices_for_area(area, h);
  if (!(estimate <= static_cast<double>(options.max_vertices))) {
    throw core::Error(
        kWhat, "target edge " + number(h) + " would need about " + number(std::round(estimate)) +
                   " vertices, more than the limit " + std::to_string(options.max_vertices) +
                   "; use a target edge >= " +
                   number(smallest_target(area, static_cast<double>(options.max_vertices))));
  }
  report.estimated_vertices = static_cast<std::size_t>(std::llround(estimate));

  const SurfaceLocator original(work);  // its own copy of the input triangles
  if (options.decimate_fine_input &&
      remesh_detail::mean_edge_length(work) < options.decimate_below * h) {
    const std::size_t target = std::max<std::size_t>(report.estimated_vertices, 4);
    if (target < work.n_vertices()) {
      report.decimated_vertices = remesh_detail::decimate_to(work, target);
    }
  }

  const double low = 4.0 / 5.0 * h;
  const double high = 4.0 / 3.0 * h;
  for (int round = 0; round < options.iterations; ++round) {
    remesh_detail::split_long_edges(work, high);
    remesh_detail::collapse_short_edges(work, low, high, options.boundary_tolerance * h);
    work.garbage_collection();
    remesh_detail::equalize_valences(work);
    remesh_detail::relax_and_project(work, original);
    ++report.iterations;
  }
  work.garbage_collection();
  work.update_normals();

  report.output_vertices = work.n_vertices();
  report.output_faces = work.n_faces();
  measure_edges(work, h, report);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace texgen::surfaces
