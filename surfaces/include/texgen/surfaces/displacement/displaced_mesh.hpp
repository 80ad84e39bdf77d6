#pragma once
/// \file
/// Displacement as geometry: the mesh is refined only where the displacement map has detail
/// that its triangles cannot follow (adaptive longest-edge bisection, conforming: no
/// T-junctions, no cracks), then every vertex moves along its normal by the map's value.

#include <cstddef>
#include <string>

#include <OpenImageIO/imagebuf.h>

#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces {

/// How finely displace_mesh() may refine.
struct DisplaceOptions {
  /// Triangles whose longest edge is at most this long (object units) are never split.
  /// 0 (default) = the size of one map texel on the surface (area-weighted mean over the
  /// faces): finer triangles could not show more of the map. >= 0.
  double target_edge_length = 0.0;
  /// A triangle is split while the map deviates from the linear interpolation of its corner
  /// values by more than this anywhere inside it (object units, sampled bilinearly at about
  /// one sample per texel). 0 (default) = 1e-3 of the bounding-box diagonal. >= 0.
  double tolerance = 0.0;
  /// Refinement stops at this many triangles (the report says so). >= 1; default 4,000,000.
  std::size_t max_triangles = 4'000'000;
  /// The map repeats outside [0,1]^2 (a tileable set) instead of clamping to its edge
  /// texels (an atlas). Default false.
  bool repeat = false;
};

/// What displace_mesh() chose, and why.
struct DisplaceReport {
  std::size_t input_triangles = 0;
  std::size_t output_triangles = 0;
  /// Edges split because their triangle met the criterion (longer than the target edge
  /// length and deviating more than the tolerance).
  std::size_t criterion_splits = 0;
  /// Edges split only to keep neighbours conforming and well shaped (longest-edge
  /// propagation); they never split an edge shorter than the target length.
  std::size_t conformity_splits = 0;
  double target_edge_length = 0.0;  ///< the value used, object units
  double tolerance = 0.0;           ///< the value used, object units
  /// Largest remaining deviation of the map from the linear interpolation over any output
  /// triangle (object units): <= tolerance unless triangles hit the edge length or the budget.
  double max_error_estimate = 0.0;
  /// Share of the input surface area (0..1) whose triangles were not split at all.
  double unrefined_area_fraction = 0.0;
  bool triangle_budget_reached = false;  ///< stopped at DisplaceOptions::max_triangles
  /// One sentence: triangle counts, the rule that stopped refinement and where it was needed.
  std::string reason;
};

/// Refines `mesh` where `displacement` needs it, then moves every vertex along its unit
/// normal by the map's value at its uv (bilinear, texel centres at (i + 0.5) / width,
/// uv origin bottom-left). A vertex on a uv seam takes the mean of the values at its
/// distinct uvs, so the surface stays watertight. New vertices get the midpoint position,
/// the normalised mean normal and, on each side of a seam, the midpoint uv of that side.
/// Output normals are recomputed from the displaced surface; uvs are kept per corner.
/// `displacement`: one float channel, object units along the normal (as in the texture set's
/// _displacement.exr). Deterministic (single-threaded). Throws core::Error when the mesh has
/// no uvs or no faces, the map is empty, not one channel or not finite, or an option is out
/// of range.
SurfaceMesh displace_mesh(const SurfaceMesh& mesh, const OIIO::ImageBuf& displacement,
                          const DisplaceOptions& options = {}, DisplaceReport* report = nullptr);

}  // namespace texgen::surfaces
