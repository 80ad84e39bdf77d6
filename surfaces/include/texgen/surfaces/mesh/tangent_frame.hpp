#pragma once
/// \file
/// Tangent frames from texture coordinates, shared by the atlas baker (which encodes
/// tangent-space normal maps) and the preview renderer (which decodes them): both must use
/// the same basis or normal maps come out wrong.
///
/// Convention (as glTF / OpenGL normal maps): tangent T points along +u, bitangent B along
/// +v (uv origin bottom-left), N the interpolated vertex normal. T is Gram-Schmidt
/// orthogonalised against N; B = handedness * cross(N, T), where handedness is +1 when the
/// face's uv mapping preserves orientation and -1 when it is mirrored.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "texgen/surfaces/mesh/surface_mesh.hpp"

namespace texgen::surfaces {

/// The uv-derived tangent basis of one triangle (not yet orthogonalised against a normal).
struct FaceTangents {
  glm::dvec3 dp_du{1.0, 0.0, 0.0};  ///< d position / d u, object units per uv unit
  glm::dvec3 dp_dv{0.0, 1.0, 0.0};  ///< d position / d v, object units per uv unit
  float handedness = 1.0f;          ///< +1 or -1, see the file comment
  bool degenerate_uvs = false;      ///< uv triangle has (almost) zero area; dp_du/dv made up
};

/// Tangents of the triangle with corners p[3] and uvs uv[3]. For degenerate uv triangles
/// (area below 1e-20 uv units^2) returns an arbitrary orthonormal frame around the face
/// normal with degenerate_uvs = true.
FaceTangents triangle_tangents(const glm::dvec3 p[3], const glm::dvec2 uv[3]);

/// triangle_tangents() of face `fh` of a mesh with halfedge uvs.
FaceTangents face_tangents(const TriMesh& mesh, TriMesh::FaceHandle fh);

/// Orthonormal shading frame at a point with unit normal `n` on a face with tangents `t`:
/// tangent = normalize(dp_du - n (n . dp_du)), bitangent = handedness * cross(n, tangent).
/// Falls back to any unit vector perpendicular to n when dp_du is parallel to n.
struct ShadingFrame {
  glm::vec3 tangent;
  glm::vec3 bitangent;
  glm::vec3 normal;
};
ShadingFrame shading_frame(const glm::dvec3& n, const FaceTangents& t);

}  // namespace texgen::surfaces
