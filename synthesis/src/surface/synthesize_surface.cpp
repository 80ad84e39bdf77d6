#include "texgen/synthesis/surface/synthesize_surface.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "plane/exemplar_stack.hpp"
#include "plane/option_checks.hpp"
#include "surface/neighbourhood_tables.hpp"
#include "surface/surface_level.hpp"
#include "surface/surface_search.hpp"
#include "surface/surface_start.hpp"
#include "texgen/core/error.hpp"
#include "texgen/surfaces/remesh/remesh.hpp"
#include "texgen/synthesis/exemplar/exemplar_checks.hpp"

namespace texgen::synthesis {
namespace {

constexpr double kCoarsestVertices = 300.0;

void check_range(const std::string& name, double value, double low, double high) {
  detail::check_option_range("surface synthesis", name, value, low, high);
}

double largest_extent(const surfaces::TriMesh& mesh) {
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (const surfaces::TriMesh::VertexHandle v : mesh.vertices()) {
    if (mesh.status(v).deleted()) continue;
    const surfaces::TriMesh::Point& p = mesh.point(v);
    lo = glm::min(lo, glm::dvec3(p[0], p[1], p[2]));
    hi = glm::max(hi, glm::dvec3(p[0], p[1], p[2]));
  }
  const glm::dvec3 size = hi - lo;
  return std::max({size.x, size.y, size.z, 0.0});
}

double texel_size_of(const Exemplar& exemplar, const surfaces::TriMesh& mesh,
                     const SurfaceOptions& options) {
  return options.texel_size > 0.0 ? options.texel_size : default_texel_size(exemplar, mesh);
}

double level_edge(const SurfaceOptions& options, double texel, int level) {
  return options.vertex_spacing * texel * static_cast<double>(1 << level);
}

int level_count(const Exemplar& exemplar, const surfaces::TriMesh& mesh,
                const SurfaceOptions& options, double texel) {
  const int most = plane::max_stack_levels(exemplar, options.neighbourhood / 2);
  int levels = options.levels > 0 ? std::min(options.levels, most) : most;
  while (levels > 1 && surfaces::estimated_remesh_vertices(
                           mesh, level_edge(options, texel, levels - 1)) < kCoarsestVertices)
    --levels;
  return levels;
}

int level_passes(const SurfaceOptions& options, int level, int levels) {
  return level == levels - 1 ? 2 * options.iterations : options.iterations;
}

/// Share of edges whose coordinates agree with the offset between their vertices.
double coherent_edge_share(const surface::SurfaceLevel& level, const std::vector<glm::ivec2>& coord,
                           double texel) {
  std::size_t coherent = 0, total = 0;
  for (int v = 0; v < level.vertex_count(); ++v) {
    const auto vi = static_cast<std::size_t>(v);
    for (int k = level.ring_start[vi]; k < level.ring_start[vi + 1]; ++k) {
      const auto u = static_cast<std::size_t>(level.ring[static_cast<std::size_t>(k)]);
      if (u < vi) continue;
      const glm::dvec2 predicted =
          glm::dvec2(coord[vi]) +
          level.exemplar_offset(v, level.position[u] - level.position[vi], texel);
      ++total;
      if (glm::length(predicted - glm::dvec2(coord[u])) <= 1.0) ++coherent;
    }
  }
  return total > 0 ? static_cast<double>(coherent) / static_cast<double>(total) : 0.0;
}

}  // namespace

void to_json(nlohmann::json& out, const SurfaceReport& report) {
  nlohmann::json levels = nlohmann::json::array();
  for (const SurfaceLevelReport& l : report.levels) {
    levels.push_back({{"level", l.level},
                      {"vertices", l.vertices},
                      {"edge", l.edge},
                      {"passes", l.passes},
                      {"mean_disc_size", l.mean_disc_size},
                      {"mean_match_error", l.mean_match_error}});
  }
  out = {{"texel_size", report.texel_size},
         {"exemplar_span", report.exemplar_span},
         {"input_vertices", report.input_vertices},
         {"levels", levels},
         {"direction_field", report.direction.to_json()},
         {"coherent_edges", report.coherent_edges},
         {"seconds", report.seconds},
         {"warnings", report.warnings}};
}

void check_surface_options(const Exemplar& exemplar, const SurfaceOptions& options) {
  if (!(std::isfinite(options.texel_size) && options.texel_size >= 0.0)) {
    throw core::Error("surface synthesis option texel_size",
                      "give a finite size in object units (0 = from the mesh's size)");
  }
  check_range("vertex_spacing", options.vertex_spacing, 1.0, 8.0);
  check_range("levels", options.levels, 0, 8);
  check_range("iterations", options.iterations, 1, 32);
  check_range("occurrence_weight", options.occurrence_weight, 0.0, 10.0);
  detail::check_neighbourhood("surface synthesis", exemplar, options.neighbourhood);
}

double default_texel_size(const Exemplar& exemplar, const surfaces::TriMesh& mesh) {
  return largest_extent(mesh) / (3.0 * exemplar.width());
}

double finest_surface_vertices(const Exemplar& exemplar, const surfaces::TriMesh& mesh,
                               const SurfaceOptions& options) {
  return surfaces::estimated_remesh_vertices(
      mesh, level_edge(options, texel_size_of(exemplar, mesh, options), 0));
}

int surface_passes(const Exemplar& exemplar, const surfaces::TriMesh& mesh,
                   const SurfaceOptions& options) {
  const int levels = level_count(exemplar, mesh, options, texel_size_of(exemplar, mesh, options));
  int passes = 0;
  for (int level = 0; level < levels; ++level) passes += level_passes(options, level, levels) + 1;
  return passes;
}

SurfaceSynthesis synthesize_surface(const Exemplar& exemplar, const surfaces::TriMesh& mesh,
                                    const SurfaceOptions& options, core::Progress& progress) {
  check_surface_options(exemplar, options);
  const auto start = std::chrono::steady_clock::now();
  const double texel = texel_size_of(exemplar, mesh, options);
  if (!(texel > 0.0)) throw core::Error("surface synthesis", "the mesh has no extent");
  const double finest = surfaces::estimated_remesh_vertices(mesh, level_edge(options, texel, 0));
  if (!(finest > 0.0)) throw core::Error("surface synthesis", "the mesh has no area");
  if (finest > static_cast<double>(options.max_vertices)) {
    const double fits = texel * std::sqrt(finest / static_cast<double>(options.max_vertices));
    throw core::Error("surface synthesis",
                      "texel size " + std::to_string(texel) + " would need about " +
                          std::to_string(static_cast<long long>(finest)) +
                          " synthesis vertices (limit " + std::to_string(options.max_vertices) +
                          "); give --texel-size " + std::to_string(fits * 1.01) + " or more");
  }
  const int radius = options.neighbourhood / 2;
  const int levels = level_count(exemplar, mesh, options, texel);

  SurfaceSynthesis result;
  result.texel_size = texel;
  result.report.texel_size = texel;
  result.report.exemplar_span = texel * exemplar.width();
  result.report.input_vertices = mesh.n_vertices();
  result.report.levels.resize(static_cast<std::size_t>(levels));
  // Finest first, each coarser level remeshed from the finer one (a clean mesh twice as fine
  // coarsens far faster than a scanned input).
  std::vector<surface::SurfaceLevel> hierarchy(static_cast<std::size_t>(levels));
  for (int level = 0; level < levels; ++level) {
    const surfaces::TriMesh& source =
        level == 0 ? mesh : hierarchy[static_cast<std::size_t>(level) - 1].mesh;
    hierarchy[static_cast<std::size_t>(level)] =
        surface::build_surface_level(source, level_edge(options, texel, level), options.direction);
    progress.advance(1);
  }
  std::vector<glm::ivec2> coord;
  for (int level = levels - 1; level >= 0; --level) {
    const double edge = level_edge(options, texel, level);
    const surface::SurfaceLevel& current = hierarchy[static_cast<std::size_t>(level)];
    const plane::StackLevel stack = plane::build_stack_level(exemplar, level, radius);
    const surface::NeighbourhoodTables tables =
        surface::build_neighbourhood_tables(current, texel, radius, stack.spacing);
    coord = level == levels - 1
                ? surface::patch_start(current, stack, texel, options.neighbourhood * stack.spacing,
                                       options.seed)
                : surface::upsample_coordinates(hierarchy[static_cast<std::size_t>(level) + 1],
                                                coord, current, stack, texel);
    const int passes = level_passes(options, level, levels);
    std::vector<float> cost;
    for (int pass = 0; pass < passes; ++pass) {
      surface::SurfaceSearchControls controls;
      controls.seed = options.seed;
      controls.stream =
          0x5F00ULL + static_cast<std::uint64_t>(level) * 1000 + static_cast<std::uint64_t>(pass);
      controls.occurrence_weight = options.occurrence_weight;
      surface::surface_search_pass(stack, tables, coord, cost, controls);
      progress.advance(1);
    }
    SurfaceLevelReport& report = result.report.levels[static_cast<std::size_t>(level)];
    report.level = level;
    report.vertices = static_cast<std::size_t>(current.vertex_count());
    report.edge = edge;
    report.passes = passes;
    report.mean_disc_size = tables.mean_disc_size;
    double sum = 0.0;
    for (const float c : cost) sum += static_cast<double>(c);
    const double elements = static_cast<double>(tables.samples) * plane::kFeatureChannels;
    report.mean_match_error =
        cost.empty() ? 0.0 : sum / (static_cast<double>(cost.size()) * elements);
  }
  surface::SurfaceLevel& finest_level = hierarchy.front();
  result.report.coherent_edges = coherent_edge_share(finest_level, coord, texel);
  result.report.direction = finest_level.field;
  result.mesh = std::move(finest_level.mesh);
  result.right = std::move(finest_level.right);
  result.up = std::move(finest_level.up);
  result.coord.resize(coord.size());
  for (std::size_t i = 0; i < coord.size(); ++i) result.coord[i] = glm::vec2(coord[i]);
  result.report.warnings = exemplar_warnings(exemplar, options.neighbourhood);
  result.report.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace texgen::synthesis
