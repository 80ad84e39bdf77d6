#pragma once
/// \file
/// Example-based synthesis over a mesh's surface (Turk 2001; Wei & Levoy 2001): the texture
/// grows coarse to fine on a hierarchy of remeshed copies of the surface, one per Gaussian
/// stack level (vertices vertex_spacing · 2^l texels apart), each vertex holding an exemplar
/// coordinate. Neighbourhoods are gathered in each vertex's tangent frame, the exemplar's up
/// along a smooth direction field (surfaces/direction_field), across triangles and charts:
/// a disc around the vertex is unfolded by a discrete exponential map, and each
/// neighbourhood sample takes the coordinate of the disc vertex nearest to it plus the
/// offset to the sample in that vertex's frame. Search is PatchMatch-style over coherent
/// candidates (the coordinates the disc's vertices imply), random samples and a halving
/// random search, Jacobi-parallel so the result does not depend on the thread count.
/// The result is baked through transfer/surface_field.hpp (any atlas, no seams: the
/// texture is a function of the position on the surface).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "texgen/core/progress.hpp"
#include "texgen/surfaces/direction_field/direction_field.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"
#include "texgen/synthesis/exemplar/exemplar.hpp"

namespace texgen::synthesis {

/// Controls of surface synthesis.
struct SurfaceOptions {
  /// Object units per exemplar texel; 0 = default: the exemplar's width spans a third of
  /// the mesh's largest bounding-box extent. Must be finite and >= 0.
  double texel_size = 0.0;
  /// Edge of the finest synthesis mesh in texels, 1..8; default 2. Finer costs more vertices
  /// (1/spacing²) and gains little: between vertices the texture is the exemplar itself.
  double vertex_spacing = 2.0;
  int neighbourhood = 7;  ///< neighbourhood edge in texels, odd, 3..15; default 7
  /// Stack levels; 0 = as many as the exemplar holds while the coarsest mesh keeps at least
  /// 300 vertices; at most 8.
  int levels = 0;
  int iterations = 8;  ///< search passes per level (the coarsest gets twice), 1..32; default 8
  /// Occurrence penalty weight, as PlaneOptions::occurrence_weight; 0..10, default 1.
  double occurrence_weight = 1.0;
  std::uint64_t seed = 1;
  surfaces::DirectionFieldOptions direction;  ///< orients the exemplar's up
  /// Refuse a texel size needing a finest mesh of more vertices than this. Default 1,000,000.
  std::size_t max_vertices = 1'000'000;
};

/// One level of the hierarchy.
struct SurfaceLevelReport {
  int level = 0;                ///< 0 = finest
  std::size_t vertices = 0;     ///< of the level's synthesis mesh
  double edge = 0.0;            ///< its target edge, object units
  int passes = 0;               ///< search passes run
  double mean_disc_size = 0.0;  ///< vertices per unfolded neighbourhood disc
  /// Mean per-element squared difference between each vertex's gathered neighbourhood and
  /// its matched exemplar neighbourhood after the last pass (the level's colours, 0..1).
  double mean_match_error = 0.0;
};

/// What a run did.
struct SurfaceReport {
  double texel_size = 0.0;                 ///< object units per texel used
  double exemplar_span = 0.0;              ///< object units one exemplar width covers
  std::size_t input_vertices = 0;          ///< of the mesh given
  std::vector<SurfaceLevelReport> levels;  ///< finest first
  surfaces::DirectionField direction;      ///< of the finest level (its `direction` emptied)
  /// Share of finest-mesh edges whose two coordinates agree (within one texel) with the
  /// offset between the vertices: how much of the surface is continuous exemplar patches.
  double coherent_edges = 0.0;
  double seconds = 0.0;
  std::vector<std::string> warnings;
};
void to_json(nlohmann::json& out, const SurfaceReport& report);

/// The synthesised surface: the finest synthesis mesh with a frame and an exemplar
/// coordinate per vertex.
struct SurfaceSynthesis {
  surfaces::TriMesh mesh;         ///< the finest level's mesh, object units
  std::vector<glm::dvec3> right;  ///< per vertex: the exemplar's +x (columns) direction, unit
  std::vector<glm::dvec3> up;     ///< per vertex: the exemplar's up (rows run down), unit
  /// Per vertex: the exemplar texel (x = column, y = row from the top, texel centres at
  /// integers) seen at the vertex.
  std::vector<glm::vec2> coord;
  double texel_size = 0.0;  ///< object units per texel
  SurfaceReport report;
};

/// Checks the options against the exemplar (not the mesh); throws core::Error naming the
/// option and its valid range.
void check_surface_options(const Exemplar& exemplar, const SurfaceOptions& options);

/// The texel size used for `mesh` when options.texel_size is 0.
double default_texel_size(const Exemplar& exemplar, const surfaces::TriMesh& mesh);

/// Synthesises over `mesh` (repaired, with vertex normals). Uses the caller's TBB arena.
/// `progress` advances by one per pass (the total is surface_passes()) plus one per level
/// built. Throws core::Error when the mesh has no area or the texel size would need more
/// than options.max_vertices vertices (saying which texel size would fit).
SurfaceSynthesis synthesize_surface(const Exemplar& exemplar, const surfaces::TriMesh& mesh,
                                    const SurfaceOptions& options, core::Progress& progress);

/// Vertices of the finest synthesis mesh synthesize_surface() would build (the estimate it
/// checks against options.max_vertices); the coarser levels add about a third more.
double finest_surface_vertices(const Exemplar& exemplar, const surfaces::TriMesh& mesh,
                               const SurfaceOptions& options);

/// Progress units synthesize_surface() reports for this mesh and these options.
int surface_passes(const Exemplar& exemplar, const surfaces::TriMesh& mesh,
                   const SurfaceOptions& options);

}  // namespace texgen::synthesis
