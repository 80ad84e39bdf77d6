#pragma once
// glTF attributes are per vertex: a mesh vertex becomes one glTF vertex per distinct
// (uv, uv handedness) among its corners. Tangents follow tangent_frame.hpp.

#include <cstdint>
#include <vector>

#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces::detail {

/// Vertex attribute arrays ready for glTF buffers (tightly packed floats).
struct GltfVertexArrays {
  std::vector<float> positions;        ///< xyz per vertex, object units
  std::vector<float> normals;          ///< unit xyz per vertex
  std::vector<float> uvs;              ///< u, v per vertex, glTF origin top-left (v = 1 - v_obj)
  std::vector<float> tangents;         ///< unit xyz + handedness w (+-1) per vertex
  std::vector<std::uint32_t> indices;  ///< 3 per triangle, counter-clockwise
  std::size_t vertex_count() const { return positions.size() / 3; }
};

/// Splits `surface` at uv seams (and where the uv handedness flips). uvs and tangents are
/// filled only when `surface.has_uvs`. Split vertices come in the order of the mesh vertices
/// they split, so a reader that welds equal positions gets the mesh's vertex order back.
/// A vertex tangent is shading_frame() of the vertex normal with the area-weighted mean of
/// the unit dp/du of the faces around that corner group (faces with degenerate uvs only
/// count when no other face does).
GltfVertexArrays split_for_gltf(const SurfaceMesh& surface);

}  // namespace texgen::surfaces::detail
