#include "io/openmesh_raw_importer.hpp"

#include <algorithm>

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/MeshIO.hh>

#include "io/import_text.hpp"
#include "mesh/library_messages.hpp"

namespace texgen::surfaces::detail {

namespace {
// Never reserve more than this up front: header counts are not trusted.
constexpr std::size_t kMaxReserve = std::size_t{1} << 22;
}  // namespace

void RawMeshImporter::note_problem(const std::string& problem) {
  if (problem_.empty()) problem_ = problem;
}

RawMeshImporter::VertexHandle RawMeshImporter::add_vertex(const Vec3f& p) {
  return add_vertex(Vec3d(p[0], p[1], p[2]));
}

RawMeshImporter::VertexHandle RawMeshImporter::add_vertex(const Vec3d& p) {
  return VertexHandle(static_cast<int>(mesh_.add_vertex({p[0], p[1], p[2]})));
}

RawMeshImporter::VertexHandle RawMeshImporter::add_vertex() {
  return add_vertex(Vec3d(0.0));
}

void RawMeshImporter::set_point(VertexHandle vh, const Vec3f& p) {
  if (vh.idx() < 0 || static_cast<std::size_t>(vh.idx()) >= mesh_.positions.size()) return;
  mesh_.positions[static_cast<std::size_t>(vh.idx())] = {p[0], p[1], p[2]};
}

RawMeshImporter::FaceHandle RawMeshImporter::add_face(const VHandles& indices) {
  const std::size_t face = mesh_.face_count();
  if (indices.size() < 3) {
    note_problem("face " + std::to_string(face) + " has " + std::to_string(indices.size()) +
                 " corner(s); a face needs at least 3");
    return FaceHandle();
  }
  corners_.clear();
  for (const VertexHandle vh : indices) {
    if (vh.idx() < 0 || static_cast<std::size_t>(vh.idx()) >= mesh_.positions.size()) {
      note_problem("face " + std::to_string(face) + " uses vertex " + std::to_string(vh.idx()) +
                   " but only " + std::to_string(mesh_.positions.size()) + " vertices exist");
      return FaceHandle();
    }
    corners_.push_back(static_cast<std::uint32_t>(vh.idx()));
  }
  mesh_.add_face(corners_);
  return FaceHandle(static_cast<int>(face));
}

void RawMeshImporter::reserve(unsigned int vertex_count, unsigned int, unsigned int face_count) {
  mesh_.positions.reserve(std::min<std::size_t>(vertex_count, kMaxReserve));
  mesh_.face_starts.reserve(std::min<std::size_t>(face_count, kMaxReserve) + 1);
  mesh_.corner_vertices.reserve(std::min<std::size_t>(3 * std::size_t{face_count}, kMaxReserve));
}

RawMesh RawMeshImporter::take_mesh() {
  return std::move(mesh_);
}

void read_with_openmesh(const std::filesystem::path& path, RawMeshImporter& importer) {
  LibraryMessageCapture capture;
  OpenMesh::IO::Options options;
  const bool ok = OpenMesh::IO::IOManager().read(path.string(), importer, options);
  if (!ok) {
    const std::string message = capture.first_line();
    fail(path, message.empty() ? "OpenMesh could not read the file"
                               : "OpenMesh could not read the file: " + message);
  }
  if (!importer.first_problem().empty()) fail(path, importer.first_problem());
}

}  // namespace texgen::surfaces::detail
