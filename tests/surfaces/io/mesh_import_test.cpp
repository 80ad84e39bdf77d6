// Reading meshes: per-corner uvs through triangulation, every format's basics, glTF's v flip
// and transforms, and a corpus of broken files that must each fail with their name.

#include "texgen/surfaces/io/import.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <tiny_gltf.h>
#include <glm/geometric.hpp>

#include "io/import_error_of.hpp"
#include "surfaces_test_support.hpp"
#include "texgen/core/error.hpp"
#include "texgen/surfaces/mesh/info.hpp"

namespace texgen::surfaces {
namespace {

using testing::data_dir;
using testing::import_error_of;
using testing::ScratchDir;

glm::dvec3 to_glm(const TriMesh::Point& p) {
  return {p[0], p[1], p[2]};
}

glm::dvec3 face_centroid(const TriMesh& mesh, TriMesh::FaceHandle fh) {
  glm::dvec3 c(0.0);
  for (const auto vh : mesh.fv_range(fh)) c += to_glm(mesh.point(vh)) / 3.0;
  return c;
}

TEST(MeshImport, QuadObjKeepsEveryCornersUvThroughTriangulation) {
  const SurfaceMesh surface = import_mesh(data_dir() / "quad_seam.obj");
  const TriMesh& mesh = surface.mesh;
  ASSERT_TRUE(surface.has_uvs);
  EXPECT_EQ(surface.build.input_polygons, 2u);
  ASSERT_EQ(mesh.n_faces(), 4u);
  // The file's uvs by (quad, OBJ vertex index - 1).
  const std::map<int, glm::dvec2> left{
      {0, {0.0, 0.0}}, {1, {0.5, 0.0}}, {4, {0.5, 1.0}}, {3, {0.0, 1.0}}};
  const std::map<int, glm::dvec2> right{
      {1, {0.6, 0.0}}, {2, {1.0, 0.0}}, {5, {1.0, 1.0}}, {4, {0.6, 1.0}}};
  for (const auto fh : mesh.faces()) {
    const auto& expected = face_centroid(mesh, fh).x < 1.0 ? left : right;
    for (const auto heh : mesh.fh_range(fh)) {
      const int v = mesh.to_vertex_handle(heh).idx();
      ASSERT_TRUE(expected.count(v)) << "vertex " << v << " in the wrong quad";
      const auto& uv = mesh.texcoord2D(heh);
      EXPECT_EQ(glm::dvec2(uv[0], uv[1]), expected.at(v)) << "vertex " << v;
    }
  }
  const MeshInfo info = inspect(surface);
  EXPECT_EQ(info.uv_seam_edges, 1u);  // the shared edge x = 1
  EXPECT_EQ(info.components, 1u);     // the seam does not cut the surface
}

TEST(MeshImport, ConcavePolygonIsEarClippedInsideItsOutline) {
  const SurfaceMesh surface = import_mesh(data_dir() / "lshape.obj");
  ASSERT_EQ(surface.mesh.n_faces(), 4u);
  double area = 0.0;
  for (const auto fh : surface.mesh.faces()) {
    std::array<glm::dvec3, 3> p;
    std::size_t i = 0;
    for (const auto vh : surface.mesh.fv_range(fh)) p[i++] = to_glm(surface.mesh.point(vh));
    const glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
    EXPECT_GT(n.z, 0.0) << "triangle turned over";
    area += 0.5 * n.z;
  }
  EXPECT_DOUBLE_EQ(area, 3.0);  // covers the L, not its notch
}

TEST(MeshImport, ObjNegativeIndicesCountBackFromTheLastVertex) {
  const RawMesh raw = read_raw_mesh(data_dir() / "negative_indices.obj");
  ASSERT_EQ(raw.face_count(), 1u);
  const auto face = raw.face(0);
  EXPECT_EQ(std::vector<std::uint32_t>(face.begin(), face.end()),
            (std::vector<std::uint32_t>{0, 1, 2, 3}));
}

TEST(MeshImport, OffAllowsCommentsBlankLinesAndCountsOnTheHeaderLine) {
  const RawMesh raw = read_raw_mesh(data_dir() / "comments.off");
  EXPECT_EQ(raw.format, "off");
  EXPECT_EQ(raw.positions.size(), 4u);
  EXPECT_EQ(raw.face_count(), 2u);
  EXPECT_EQ(raw.positions[3], glm::dvec3(0, 1, 0));
}

TEST(MeshImport, PlyVertexTexcoordsBecomeCornerUvs) {
  const RawMesh raw = read_raw_mesh(data_dir() / "texcoords.ply");
  ASSERT_TRUE(raw.has_uvs());
  for (std::size_t c = 0; c < raw.corner_count(); ++c) {
    const glm::dvec3& p = raw.positions[raw.corner_vertices[c]];
    EXPECT_EQ(raw.corner_uvs[c], glm::dvec2(p.x, p.y));  // s = x, t = y in that file
  }
}

template <typename T>
void put(std::ofstream& out, T value, bool big_endian) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (big_endian != (std::endian::native == std::endian::big))
    std::reverse(bytes, bytes + sizeof(T));
  out.write(reinterpret_cast<const char*>(bytes), sizeof(T));
}

TEST(MeshImport, BinaryPlyReadsInBothByteOrders) {
  ScratchDir dir;
  const std::array<glm::vec3, 4> points{glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0),
                                        glm::vec3(0, 0, 1.5f)};
  const std::array<std::array<std::int32_t, 3>, 4> faces{
      {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}}};
  for (const bool big : {false, true}) {
    const auto path = dir / (big ? "big.ply" : "little.ply");
    {
      std::ofstream out(path, std::ios::binary);
      out << "ply\nformat " << (big ? "binary_big_endian" : "binary_little_endian")
          << " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
             "property uchar red\nelement face 4\nproperty list uchar int vertex_indices\n"
             "end_header\n";
      for (const glm::vec3& p : points) {
        put(out, p.x, big);
        put(out, p.y, big);
        put(out, p.z, big);
        put(out, std::uint8_t{200}, big);
      }
      for (const auto& f : faces) {
        put(out, std::uint8_t{3}, big);
        for (const std::int32_t v : f) put(out, v, big);
      }
    }
    const MeshInfo info = inspect(read_raw_mesh(path));
    EXPECT_EQ(info.vertices, 4u) << path;
    EXPECT_EQ(info.genus, 0) << path;
    EXPECT_EQ(info.bbox_max, glm::dvec3(1, 1, 1.5)) << path;
  }
}

TEST(MeshImport, StlCornersAreMergedIntoSharedVertices) {
  const MeshInfo ascii = inspect(read_raw_mesh(data_dir() / "two_triangles.stl"));
  EXPECT_EQ(ascii.vertices, 4u);
  EXPECT_EQ(ascii.faces, 2u);
  EXPECT_EQ(ascii.boundary_loops, 1u);

  ScratchDir dir;
  const auto path = dir / "square.stl";
  {
    std::ofstream out(path, std::ios::binary);
    out << std::string(80, ' ');
    put(out, std::uint32_t{2}, false);
    const float tris[2][9] = {{0, 0, 0, 1, 0, 0, 1, 1, 0}, {0, 0, 0, 1, 1, 0, 0, 1, 0}};
    for (const auto& t : tris) {
      for (const float n : {0.0f, 0.0f, 1.0f}) put(out, n, false);
      for (const float c : t) put(out, c, false);
      put(out, std::uint16_t{0}, false);
    }
  }
  const MeshInfo binary = inspect(read_raw_mesh(path));
  EXPECT_EQ(binary.vertices, 4u);
  EXPECT_EQ(binary.faces, 2u);
}

// A unit quad as two triangles on six vertices (split the way exporters write them), with
// uvs in glTF's top-left convention, under one node.
void write_quad_gltf(const std::filesystem::path& path, bool binary,
                     const std::vector<double>& translation, const std::vector<double>& scale) {
  const std::array<float, 18> positions{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0};
  const std::array<float, 12> uvs{0.0f, 0.25f, 1.0f, 0.25f, 1.0f, 1.0f,
                                  0.0f, 0.25f, 1.0f, 1.0f,  0.0f, 1.0f};
  tinygltf::Model model;
  model.asset.version = "2.0";
  tinygltf::Buffer buffer;
  buffer.data.resize(sizeof positions + sizeof uvs);
  std::memcpy(buffer.data.data(), positions.data(), sizeof positions);
  std::memcpy(buffer.data.data() + sizeof positions, uvs.data(), sizeof uvs);
  model.buffers.push_back(buffer);
  for (const auto& [offset, length] :
       {std::pair{std::size_t{0}, sizeof positions}, std::pair{sizeof positions, sizeof uvs}}) {
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = offset;
    view.byteLength = length;
    view.target = TINYGLTF_TARGET_ARRAY_BUFFER;
    model.bufferViews.push_back(view);
  }
  tinygltf::Accessor position;
  position.bufferView = 0;
  position.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  position.count = 6;
  position.type = TINYGLTF_TYPE_VEC3;
  position.minValues = {0, 0, 0};
  position.maxValues = {1, 1, 0};
  tinygltf::Accessor texcoord;
  texcoord.bufferView = 1;
  texcoord.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  texcoord.count = 6;
  texcoord.type = TINYGLTF_TYPE_VEC2;
  model.accessors = {position, texcoord};
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.attributes = {{"POSITION", 0}, {"TEXCOORD_0", 1}};
  tinygltf::Mesh mesh;
  mesh.primitives.push_back(primitive);
  model.meshes.push_back(mesh);
  tinygltf::Node node;
  node.mesh = 0;
  node.translation = translation;
  node.scale = scale;
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes = {0};
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  tinygltf::TinyGLTF writer;
  ASSERT_TRUE(writer.WriteGltfSceneToFile(&model, path.string(), true, true, true, binary));
}

TEST(MeshImport, GltfWeldsSplitVerticesAndFlipsV) {
  ScratchDir dir;
  for (const bool binary : {false, true}) {
    const auto path = dir / (binary ? "quad.glb" : "quad.gltf");
    write_quad_gltf(path, binary, {}, {});
    const RawMesh raw = read_raw_mesh(path);
    EXPECT_EQ(raw.format, binary ? "glb" : "gltf");
    EXPECT_EQ(raw.positions.size(), 4u) << "split corners at equal positions merge";
    ASSERT_EQ(raw.face_count(), 2u);
    ASSERT_TRUE(raw.has_uvs());
    for (std::size_t c = 0; c < raw.corner_count(); ++c) {
      const glm::dvec3& p = raw.positions[raw.corner_vertices[c]];
      // File v is 0.25 at y = 0 and 1 at y = 1; ours is 1 - v.
      EXPECT_DOUBLE_EQ(raw.corner_uvs[c].x, p.x);
      EXPECT_DOUBLE_EQ(raw.corner_uvs[c].y, p.y == 0.0 ? 0.75 : 0.0);
    }
    EXPECT_EQ(inspect(raw).uv_seam_edges, 0u);
  }
}

TEST(MeshImport, GltfNodeTransformsApplyAndMirroringKeepsFacesOutward) {
  ScratchDir dir;
  const auto path = dir / "mirrored.gltf";
  write_quad_gltf(path, false, {10.0, 0.0, 0.0}, {-2.0, 1.0, 1.0});
  const SurfaceMesh surface = import_mesh(path);
  const MeshInfo info = inspect(surface);
  EXPECT_EQ(info.bbox_min, glm::dvec3(8, 0, 0));
  EXPECT_EQ(info.bbox_max, glm::dvec3(10, 1, 0));
  for (const auto fh : surface.mesh.faces()) {
    EXPECT_GT(surface.mesh.normal(fh)[2], 0.0) << "mirroring must not turn the quad over";
  }
}

TEST(MeshImport, BrokenFilesEachFailWithTheirNameAndPrintNothing) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(data_dir() / "broken")) {
    files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 30u);
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  for (const auto& path : files) {
    try {
      import_mesh(path);
      ADD_FAILURE() << path << " was accepted";
    } catch (const core::Error& e) {
      EXPECT_EQ(e.subject(), path.string());
      EXPECT_NE(std::string(e.what()).find(path.filename().string()), std::string::npos);
      EXPECT_FALSE(e.reason().empty()) << path;
    }
  }
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

TEST(MeshImport, ErrorsSayWhatIsWrong) {
  const auto broken = data_dir() / "broken";
  EXPECT_NE(import_error_of(broken / "truncated.off").find("truncated"), std::string::npos);
  EXPECT_NE(import_error_of(broken / "truncated_faces.ply").find("truncated"), std::string::npos);
  EXPECT_NE(import_error_of(broken / "truncated.stl").find("truncated"), std::string::npos);
  EXPECT_NE(import_error_of(broken / "bad_index.obj").find("line 4"), std::string::npos);
  EXPECT_NE(import_error_of(broken / "huge_counts.off").find("4000000000"), std::string::npos);
  EXPECT_NE(import_error_of(broken / "huge_counts.ply").find("4000000000"), std::string::npos);
  EXPECT_NE(import_error_of(broken / "nan_vertex.obj").find("NaN"), std::string::npos);
  EXPECT_NE(import_error_of(broken / "inf_vertex.obj").find("infinite"), std::string::npos);
  EXPECT_NE(import_error_of(broken / "no_faces.obj").find("no faces"), std::string::npos);
  EXPECT_NE(import_error_of(broken / "out_of_bounds.gltf").find("POSITION"), std::string::npos);
  const std::string unknown = import_error_of(broken / "unknown_format.xyz");
  for (const auto ext : supported_mesh_extensions()) {
    EXPECT_NE(unknown.find(std::string(ext)), std::string::npos) << ext;
  }
  EXPECT_NE(import_error_of(data_dir() / "does_not_exist.obj").find("no such file"),
            std::string::npos);
  ScratchDir dir;
  std::filesystem::create_directory(dir / "folder.obj");
  EXPECT_NE(import_error_of(dir / "folder.obj").find("directory"), std::string::npos);
}

TEST(MeshImport, NonFiniteCoordinatesAreReadForInspectionButRefusedForUse) {
  const auto path = data_dir() / "broken" / "nan_vertex.obj";
  const RawMesh raw = read_raw_mesh(path);
  EXPECT_EQ(inspect(raw).non_finite_vertices, 1u);
  EXPECT_THROW(import_mesh(path), core::Error);
  EXPECT_EQ(inspect(read_raw_mesh(data_dir() / "broken" / "nan_vertex.ply")).non_finite_vertices,
            1u);
}

TEST(MeshImport, ExtensionsAreMatchedWithoutCase) {
  ScratchDir dir;
  std::filesystem::copy_file(data_dir() / "comments.off", dir / "SQUARE.OFF");
  EXPECT_EQ(read_raw_mesh(dir / "SQUARE.OFF").face_count(), 2u);
}

}  // namespace
}  // namespace texgen::surfaces
