#pragma once
// An OpenMesh IO importer that records what a reader delivers as a RawMesh, instead of
// building a PolyMesh: nothing is refused, split or dropped, so inspection sees the file's
// real faces. Index problems are remembered (readers cannot be stopped mid-file) and
// reported afterwards. Used for STL, whose readers need nothing but points and faces.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <OpenMesh/Core/IO/importer/BaseImporter.hh>

#include "texgen/surfaces/mesh/raw_mesh.hpp"

namespace texgen::surfaces::detail {

class RawMeshImporter : public OpenMesh::IO::BaseImporter {
 public:
  /// The mesh read so far (positions and faces; readers' colours, normals and texcoords
  /// are ignored).
  RawMesh take_mesh();
  /// The first problem met while recording (bad vertex index, short face), if any.
  const std::string& first_problem() const { return problem_; }

  using VHandles = OpenMesh::IO::BaseImporter::VHandles;
  using VertexHandle = OpenMesh::VertexHandle;
  using HalfedgeHandle = OpenMesh::HalfedgeHandle;
  using EdgeHandle = OpenMesh::EdgeHandle;
  using FaceHandle = OpenMesh::FaceHandle;
  using Vec2f = OpenMesh::Vec2f;
  using Vec3f = OpenMesh::Vec3f;
  using Vec3d = OpenMesh::Vec3d;
  using Vec4f = OpenMesh::Vec4f;
  using Vec3uc = OpenMesh::Vec3uc;
  using Vec4uc = OpenMesh::Vec4uc;
  using StatusInfo = OpenMesh::Attributes::StatusInfo;

  VertexHandle add_vertex(const Vec3f& p) override;
  VertexHandle add_vertex(const Vec3d& p) override;
  VertexHandle add_vertex() override;
  void set_point(VertexHandle vh, const Vec3f& p) override;
  FaceHandle add_face(const VHandles& indices) override;
  void reserve(unsigned int vertex_count, unsigned int edge_count,
               unsigned int face_count) override;
  std::size_t n_vertices() const override { return mesh_.positions.size(); }
  std::size_t n_faces() const override { return mesh_.face_count(); }
  std::size_t n_edges() const override { return 0; }

  // Everything else a reader may offer is not needed for the surface.
  HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }
  FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_normal(VertexHandle, const Vec3f&) override {}
  void set_normal(VertexHandle, const Vec3d&) override {}
  void set_color(VertexHandle, const Vec3uc&) override {}
  void set_color(VertexHandle, const Vec4uc&) override {}
  void set_color(VertexHandle, const Vec3f&) override {}
  void set_color(VertexHandle, const Vec4f&) override {}
  void set_texcoord(VertexHandle, const Vec2f&) override {}
  void set_status(VertexHandle, const StatusInfo&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const Vec2f&) override {}
  void set_texcoord(VertexHandle, const Vec3f&) override {}
  void set_texcoord(HalfedgeHandle, const Vec3f&) override {}
  void set_status(HalfedgeHandle, const StatusInfo&) override {}
  void set_color(EdgeHandle, const Vec3uc&) override {}
  void set_color(EdgeHandle, const Vec4uc&) override {}
  void set_color(EdgeHandle, const Vec3f&) override {}
  void set_color(EdgeHandle, const Vec4f&) override {}
  void set_status(EdgeHandle, const StatusInfo&) override {}
  void set_normal(FaceHandle, const Vec3f&) override {}
  void set_normal(FaceHandle, const Vec3d&) override {}
  void set_color(FaceHandle, const Vec3uc&) override {}
  void set_color(FaceHandle, const Vec4uc&) override {}
  void set_color(FaceHandle, const Vec3f&) override {}
  void set_color(FaceHandle, const Vec4f&) override {}
  void set_status(FaceHandle, const StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}

 private:
  void note_problem(const std::string& problem);

  RawMesh mesh_;
  std::vector<std::uint32_t> corners_;
  std::string problem_;
};

/// Runs OpenMesh's reader for the file's extension into `importer`, with its messages
/// captured. Throws core::Error(path, ...) quoting OpenMesh's message when the reader fails,
/// and when the importer noted a problem.
void read_with_openmesh(const std::filesystem::path& path, RawMeshImporter& importer);

}  // namespace texgen::surfaces::detail
