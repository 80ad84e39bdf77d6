#pragma once
/// \file
/// Automatic UV atlas for meshes without uvs (or to replace them): charts grown from seed
/// faces (their boundaries then straightened), flattened one by one with least-squares
/// conformal maps (LSCM), split and redone when they come out flipped or over-stretched,
/// merged with their neighbours while the merged chart still flattens within the limits
/// (fewer, larger charts: shorter seams), split again where a chart sprawls (fills little of
/// its bounding box, or holds a big share of the mesh: such charts leave gaps in the map),
/// then packed into a square map at one common texel density, each chart turned to the best
/// of 8 orientations (its minimal bounding box and 45 degrees from it, each in 4 quarter
/// turns) and placed on a bit map of the texels the charts touch, so that charts nest into
/// each other's gaps. Also measures an existing uv layout with the same figures.
///
/// Figures (the same for build_atlas() and measure_atlas()):
/// - L2 stretch (Sander et al. 2001): per triangle sqrt((G^2 + g^2) / 2), G and g the singular
///   values of the Jacobian from uv to 3D, with the uvs first scaled by one global factor so
///   that the total uv area equals the total 3D area (the global scale is removed). The atlas
///   value is sqrt(sum(A_i L2_i^2) / sum(A_i)), A_i the 3D triangle areas. 1 = isometric;
///   infinite when a triangle with 3D area has zero uv area.
/// - packing efficiency: total uv area of the triangles / area of the unit square (the
///   padding between charts does not count as used).
/// - flipped triangle: uv signed area <= 0 in a chart whose total uv area is positive (the
///   sign flipped for a mirrored chart).
/// - seam length: total 3D length of the edges whose two faces give either end different uvs,
///   divided by sqrt(total 3D area) (so independent of the mesh's scale; mesh borders are not
///   seams).
///
/// Determinism: the same mesh and options give bit-identical uvs whatever the thread count.

#include <cstddef>

#include "texgen/core/progress.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces {

/// How build_atlas() cuts, flattens and packs.
struct AtlasOptions {
  /// Texels per side of the square map the atlas is packed for; >= 16. Default 2048.
  int map_size = 2048;
  /// > 0: fixed density in texels per object unit (build_atlas() throws when the charts do
  /// not fit the map at that density); 0 (default): as dense as map_size allows.
  double texels_per_unit = 0.0;
  /// Empty texels kept between charts and between a chart and the map border; >= 0.
  /// Default 4.
  int padding_texels = 4;
  /// A chart grows only over faces whose normal is within this angle of the chart's mean
  /// normal, in degrees, in (0, 90). Default 60.
  double max_normal_deviation_deg = 60.0;
  /// A chart whose own L2 stretch exceeds this after flattening is split and redone; >= 1.
  /// Default 1.15.
  double max_stretch = 1.15;
};

/// What an atlas is like (see the file comment for the definitions).
struct AtlasReport {
  std::size_t charts = 0;             ///< uv-connected pieces of the layout
  std::size_t triangles = 0;          ///< faces measured
  std::size_t flipped_triangles = 0;  ///< see the file comment; build_atlas() gives 0
  double l2_stretch = 1.0;            ///< area-weighted L2 stretch, >= 1
  double packing_efficiency = 0.0;    ///< total uv area / unit square area, in [0, 1]
  double seam_length = 0.0;           ///< seam edges' 3D length / sqrt(3D area), >= 0
  /// Map texels per object unit: exact for build_atlas() (one density for all charts),
  /// the area-weighted mean map_size * sqrt(uv area / 3D area) for measure_atlas().
  double texels_per_unit = 0.0;
  int map_size = 0;        ///< map size the figures refer to, texels per side
  std::size_t splits = 0;  ///< build_atlas(): charts split (flipped, stretched or sprawling)
  std::size_t merges = 0;  ///< build_atlas(): pairs of charts merged after flattening
  double seconds = 0.0;    ///< build_atlas(): wall time; measure_atlas(): 0
};

/// Cuts `mesh` into charts, flattens and packs them, and writes per-halfedge uvs in [0, 1]^2
/// (OBJ convention, origin bottom-left) into mesh.mesh; sets mesh.has_uvs. Every corner of a
/// chart gets the chart's uv of its vertex; edges between charts become uv seams. Zero-area
/// triangles get a small chart of their own (a made-up triangle), so no uv is NaN and none
/// is flipped. `progress` advances by one unit per face (make it with total n_faces()).
/// Throws core::Error for a mesh without faces, invalid options, or charts that do not fit
/// the map at options.texels_per_unit (or at all, with too many charts for the padding).
AtlasReport build_atlas(SurfaceMesh& mesh, const AtlasOptions& options, core::Progress& progress);

/// Measures the existing uv layout of `mesh` (e.g. an imported one) for a `map_size`^2 map
/// (>= 1): charts are the pieces connected across edges whose two sides have the same uvs.
/// Throws core::Error when the mesh has no uvs or no faces.
AtlasReport measure_atlas(const SurfaceMesh& mesh, int map_size);

}  // namespace texgen::surfaces
