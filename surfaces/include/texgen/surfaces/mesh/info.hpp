#pragma once
/// \file
/// Inspection: counts, topology and defects of a mesh, computed on its raw face lists so
/// that what OpenMesh cannot hold (edges with three faces, repeated corners) is seen too.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json_fwd.hpp>

#include "texgen/surfaces/mesh/raw_mesh.hpp"
#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces {

/// One connected component (faces joined through shared vertices).
struct ComponentInfo {
  std::size_t vertices = 0;
  std::size_t edges = 0;
  std::size_t faces = 0;
  std::size_t boundary_loops = 0;
  long euler_characteristic = 0;  ///< V - E + F
  bool manifold = true;           ///< no non-manifold edge or vertex
  bool orientable = true;         ///< faces can be oriented consistently
  /// From V - E + F = 2 - 2g - b; empty when the component is not a manifold orientable
  /// surface (the formula does not apply).
  std::optional<long> genus;
};

/// Everything `texgen mesh info` reports.
struct MeshInfo {
  std::string source;
  std::string format;
  std::size_t vertices = 0;               ///< vertex records in the input
  std::size_t unreferenced_vertices = 0;  ///< vertices no face uses
  std::size_t faces = 0;                  ///< input polygons
  std::size_t triangles = 0;              ///< after triangulation (sum of corners - 2)
  std::size_t edges = 0;                  ///< distinct undirected edges
  std::size_t components = 0;
  std::size_t boundary_edges = 0;  ///< edges with exactly one face
  std::size_t boundary_loops = 0;
  long euler_characteristic = 0;  ///< V - E + F over referenced vertices
  /// Sum of the components' genera; empty when any component has none.
  std::optional<long> genus;
  std::size_t non_manifold_edges = 0;     ///< edges with more than two faces
  std::size_t non_manifold_vertices = 0;  ///< vertices whose faces form several fans
  /// Faces OpenMesh's add_face refuses when the TriMesh is built (split off onto copies of
  /// their vertices by build_surface_mesh()); counted in triangles.
  std::size_t non_manifold_faces = 0;
  /// Interior edges whose two faces run the same way along them (a flipped face).
  std::size_t inconsistently_oriented_edges = 0;
  std::size_t degenerate_faces = 0;     ///< repeated vertex or (near-)zero area
  std::size_t duplicate_faces = 0;      ///< same vertex set as an earlier face
  std::size_t non_finite_vertices = 0;  ///< a NaN or infinite coordinate
  glm::dvec3 bbox_min{0.0};             ///< over finite vertices; zero when none
  glm::dvec3 bbox_max{0.0};
  bool has_uvs = false;
  /// Interior edges whose two faces give different uvs at an endpoint.
  std::size_t uv_seam_edges = 0;
  std::vector<ComponentInfo> component_details;  ///< in order of their lowest vertex

  double bbox_diagonal() const;
  bool closed() const { return boundary_edges == 0; }
};

/// A face counts as degenerate (besides repeating a vertex) when twice its area is at most
/// this fraction of its longest edge squared, i.e. its corners are collinear to ~1e-12.
inline constexpr double kDegenerateAreaRatio = 1e-12;

/// Inspects `raw`. Also builds the TriMesh once to count the faces OpenMesh refuses (when all
/// coordinates are finite).
MeshInfo inspect(const RawMesh& raw);

/// Inspects a built mesh (its triangles; refused faces as recorded in `mesh.build`).
MeshInfo inspect(const SurfaceMesh& mesh);

/// JSON form, keys as the field names; genus null when undefined.
void to_json(nlohmann::json& j, const ComponentInfo& c);
void to_json(nlohmann::json& j, const MeshInfo& info);

}  // namespace texgen::surfaces
