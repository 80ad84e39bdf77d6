// Writing textured meshes: OBJ + MTL, glTF 2.0 and PLY each read back through the importer
// with the same positions, faces and uvs (seams included); the MTL, glTF JSON and PLY bytes
// hold what the formats' readers need; staging lands mesh and texture set together.

#include "texgen/surfaces/io/export.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <OpenImageIO/imagebufalgo.h>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "surfaces_test_support.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/staged_files.hpp"
#include "texgen/core/texture_set.hpp"
#include "texgen/surfaces/io/import.hpp"
#include "texgen/surfaces/mesh/generators.hpp"

namespace texgen::surfaces {
namespace {

using testing::ScratchDir;
using testing::shared_meshes_dir;

#define REQUIRE_SHARED_MESHES()                                                         \
  if (!std::filesystem::is_directory(shared_meshes_dir())) {                            \
    GTEST_SKIP() << "no shared test data at " << shared_meshes_dir() << " (CI has it)"; \
  }

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::pair<std::string, SurfaceMesh>> generated_meshes() {
  std::vector<std::pair<std::string, SurfaceMesh>> meshes;
  meshes.emplace_back("sphere", build_surface_mesh(make_uv_sphere(8, 12)));
  meshes.emplace_back("torus", build_surface_mesh(make_torus(12, 8)));
  meshes.emplace_back("cube", build_surface_mesh(make_cube()));
  return meshes;
}

/// How precisely a format stores numbers: exact doubles (OBJ) or floats (glTF, PLY).
enum class Precision { Double, Float };

double stored(double value, Precision precision) {
  return precision == Precision::Double ? value : static_cast<double>(static_cast<float>(value));
}

/// `back` has `original`'s vertices (same indices, positions as stored) and the same faces in
/// the same order, each with the same (vertex, uv) corners up to a cyclic rotation.
void expect_same_surface(const SurfaceMesh& original, const SurfaceMesh& back, Precision precision,
                         bool uvs_flipped_twice = false) {
  const RawMesh a = to_raw_mesh(original);
  const RawMesh b = to_raw_mesh(back);
  ASSERT_EQ(b.positions.size(), a.positions.size());
  ASSERT_EQ(b.face_count(), a.face_count());
  ASSERT_EQ(back.has_uvs, original.has_uvs);
  for (std::size_t v = 0; v < a.positions.size(); ++v) {
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(b.positions[v][i], stored(a.positions[v][i], precision)) << "vertex " << v;
    }
  }
  for (std::size_t f = 0; f < a.face_count(); ++f) {
    const auto fa = a.face(f);
    const auto fb = b.face(f);
    ASSERT_EQ(fb.size(), 3u);
    std::size_t shift = 0;
    while (shift < 3 && fb[shift] != fa[0]) ++shift;
    ASSERT_LT(shift, 3u) << "face " << f << " lost its first vertex";
    for (std::size_t k = 0; k < 3; ++k) {
      ASSERT_EQ(fb[(k + shift) % 3], fa[k]) << "face " << f;
      if (!original.has_uvs) continue;
      const glm::dvec2 ua = a.face_uvs(f)[k];
      const glm::dvec2 ub = b.face_uvs(f)[(k + shift) % 3];
      // glTF stores 1 - v as a float and the importer flips it back.
      const double expected_v =
          uvs_flipped_twice ? 1.0 - stored(1.0 - ua.y, precision) : stored(ua.y, precision);
      ASSERT_EQ(ub.x, stored(ua.x, precision)) << "face " << f << " corner " << k;
      ASSERT_EQ(ub.y, expected_v) << "face " << f << " corner " << k;
    }
  }
}

std::size_t distinct_uvs(const SurfaceMesh& surface) {
  std::set<std::pair<double, double>> uvs;
  for (const auto heh : surface.mesh.halfedges()) {
    if (surface.mesh.is_boundary(heh)) continue;
    const auto& t = surface.mesh.texcoord2D(heh);
    uvs.insert({t[0], t[1]});
  }
  return uvs.size();
}

std::size_t distinct_vertex_uv_pairs(const SurfaceMesh& surface) {
  std::set<std::tuple<int, double, double>> pairs;
  for (const auto heh : surface.mesh.halfedges()) {
    if (surface.mesh.is_boundary(heh)) continue;
    const auto& t = surface.mesh.texcoord2D(heh);
    pairs.insert({surface.mesh.to_vertex_handle(heh).idx(), t[0], t[1]});
  }
  return pairs.size();
}

std::size_t count_lines_starting(const std::string& text, const std::string& prefix) {
  std::size_t n = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(prefix, 0) == 0) ++n;
  }
  return n;
}

TEST(MeshExport, ObjRoundTripKeepsPositionsFacesAndUvsExactly) {
  ScratchDir dir;
  for (const auto& [name, mesh] : generated_meshes()) {
    SCOPED_TRACE(name);
    write_obj(mesh, material_for_texture_set(name, 0.05f), dir / (name + ".obj"));
    expect_same_surface(mesh, import_mesh(dir / (name + ".obj")), Precision::Double);
  }
}

TEST(MeshExport, ObjSharesTexcoordsOfEqualUvsAndKeepsSeams) {
  ScratchDir dir;
  const SurfaceMesh sphere = build_surface_mesh(make_uv_sphere(8, 12));
  write_obj(sphere, MaterialFiles{}, dir / "sphere.obj");
  const std::string obj = read_file(dir / "sphere.obj");
  EXPECT_EQ(count_lines_starting(obj, "v "), sphere.mesh.n_vertices());
  EXPECT_EQ(count_lines_starting(obj, "vn "), sphere.mesh.n_vertices());
  EXPECT_EQ(count_lines_starting(obj, "vt "), distinct_uvs(sphere));
  EXPECT_EQ(count_lines_starting(obj, "f "), sphere.mesh.n_faces());
  // The seam at u = 0 / u = 1 gives some vertices two uvs: more vt than v.
  EXPECT_GT(distinct_uvs(sphere), sphere.mesh.n_vertices());
  EXPECT_NE(obj.find("mtllib sphere.mtl\n"), std::string::npos);
  EXPECT_NE(obj.find("usemtl material\n"), std::string::npos);
}

TEST(MeshExport, ObjNormalsAreTheMeshsUnitVertexNormals) {
  ScratchDir dir;
  const SurfaceMesh torus = build_surface_mesh(make_torus(12, 8));
  write_obj(torus, MaterialFiles{}, dir / "torus.obj");
  std::istringstream lines(read_file(dir / "torus.obj"));
  std::size_t v = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("vn ", 0) != 0) continue;
    std::istringstream values(line.substr(3));
    glm::dvec3 n;
    values >> n.x >> n.y >> n.z;
    const auto& expected = torus.mesh.normal(TriMesh::VertexHandle(static_cast<int>(v)));
    EXPECT_NEAR(glm::length(n), 1.0, 1e-12);
    EXPECT_NEAR(n.x, expected[0], 1e-12);
    EXPECT_NEAR(n.y, expected[1], 1e-12);
    EXPECT_NEAR(n.z, expected[2], 1e-12);
    ++v;
  }
  EXPECT_EQ(v, torus.mesh.n_vertices());
}

/// The MTL write_obj() writes for the cube with `material` in `flavour`.
std::string cube_mtl(const MaterialFiles& material, MtlFlavour flavour) {
  ScratchDir dir;
  write_obj(build_surface_mesh(make_cube()), material, dir / "box.obj", flavour);
  return read_file(dir / "box.mtl");
}

MaterialFiles rock_material() {
  MaterialFiles material = material_for_texture_set("rock", 0.125f);
  material.ka = glm::vec3(0.1f, 0.2f, 0.3f);
  material.kd = glm::vec3(0.9f, 0.8f, 0.7f);
  material.ks = glm::vec3(0.5f);
  material.ns = 64.0f;
  return material;
}

/// The MTL of rock_material() in `flavour`, whose map lines are `map_lines`.
std::string rock_mtl(const std::string& flavour, const std::string& map_lines) {
  return "# texgen material (" + flavour +
         " flavour)\n"
         "newmtl rock\n"
         "Ka 0.1 0.2 0.3\n"
         "Kd 0.9 0.8 0.7\n"
         "Ks 0.5 0.5 0.5\n"
         "Ns 64\n"
         "illum 2\n"
         "map_Kd rock_basecolor.png\n" +
         map_lines;
}

TEST(MeshExport, SpecMtlNamesHeightOnMapBumpNormalOnNormAndDisplacementOnDisp) {
  EXPECT_EQ(cube_mtl(rock_material(), MtlFlavour::spec),
            rock_mtl("spec",
                     "map_Bump -bm 0.25 rock_height.png\n"
                     "disp rock_displacement.exr\n"
                     "norm rock_normal.png\n"));
}

TEST(MeshExport, BlenderMtlNamesTheNormalMapOnMapBumpAtStrengthOne) {
  const std::string expected = rock_mtl("blender",
                                        "map_Bump -bm 1 rock_normal.png\n"
                                        "disp rock_displacement.exr\n");
  EXPECT_EQ(cube_mtl(rock_material(), MtlFlavour::blender), expected);
  // The default flavour is Blender's.
  ScratchDir dir;
  write_obj(build_surface_mesh(make_cube()), rock_material(), dir / "box.obj");
  EXPECT_EQ(read_file(dir / "box.mtl"), expected);
}

TEST(MeshExport, MtlLeavesOutMapsThatAreNotNamed) {
  MaterialFiles material;
  material.basecolor = "only_colour.png";
  for (const MtlFlavour flavour : {MtlFlavour::blender, MtlFlavour::spec}) {
    SCOPED_TRACE(mtl_flavour_name(flavour));
    const std::string mtl = cube_mtl(material, flavour);
    EXPECT_NE(mtl.find("map_Kd only_colour.png\n"), std::string::npos);
    EXPECT_EQ(mtl.find("map_Bump"), std::string::npos);
    EXPECT_EQ(mtl.find("disp"), std::string::npos);
    EXPECT_EQ(mtl.find("norm"), std::string::npos);
  }
  // Blender's flavour has no key for a height map alone.
  material.height = "only_height.png";
  EXPECT_EQ(cube_mtl(material, MtlFlavour::blender).find("only_height"), std::string::npos);
  EXPECT_NE(cube_mtl(material, MtlFlavour::spec).find("map_Bump -bm 1 only_height.png\n"),
            std::string::npos);
}

TEST(MeshExport, GltfRoundTripKeepsPositionsFacesAndUvsToFloatPrecision) {
  ScratchDir dir;
  for (const auto& [name, mesh] : generated_meshes()) {
    SCOPED_TRACE(name);
    write_gltf(mesh, material_for_texture_set(name, 0.05f), dir / (name + ".gltf"));
    EXPECT_TRUE(std::filesystem::exists(dir / (name + ".bin")));
    expect_same_surface(mesh, import_mesh(dir / (name + ".gltf")), Precision::Float, true);
  }
}

struct GltfFile {
  nlohmann::json json;
  std::string bin;

  template <typename T>
  std::vector<T> accessor(int index) const {
    const auto& a = json["accessors"][static_cast<std::size_t>(index)];
    const auto& view = json["bufferViews"][a["bufferView"].get<std::size_t>()];
    const std::size_t offset = view.value("byteOffset", std::size_t{0});
    const std::size_t components = a["type"] == "SCALAR" ? 1
                                   : a["type"] == "VEC2" ? 2
                                   : a["type"] == "VEC3" ? 3
                                                         : 4;
    std::vector<T> values(a["count"].get<std::size_t>() * components);
    std::memcpy(values.data(), bin.data() + offset, values.size() * sizeof(T));
    return values;
  }
  int attribute(const std::string& name) const {
    return json["meshes"][0]["primitives"][0]["attributes"][name].get<int>();
  }
};

GltfFile read_gltf_file(const ScratchDir& dir, const std::string& stem) {
  GltfFile file;
  file.json = nlohmann::json::parse(read_file(dir / (stem + ".gltf")));
  file.bin = read_file(dir / (stem + ".bin"));
  return file;
}

TEST(MeshExport, GltfFlipsVToTheTopLeftOriginAndSplitsVerticesOnlyAtSeams) {
  ScratchDir dir;
  const SurfaceMesh sphere = build_surface_mesh(make_uv_sphere(8, 12));
  write_gltf(sphere, MaterialFiles{}, dir / "sphere.gltf");
  const GltfFile file = read_gltf_file(dir, "sphere");
  const auto positions = file.accessor<float>(file.attribute("POSITION"));
  const auto uvs = file.accessor<float>(file.attribute("TEXCOORD_0"));
  EXPECT_EQ(positions.size() / 3, distinct_vertex_uv_pairs(sphere));
  // Every glTF vertex is a (vertex, uv) corner of the mesh with v = 1 - v_obj.
  std::set<std::tuple<float, float, float, float, float>> corners;
  for (const auto heh : sphere.mesh.halfedges()) {
    if (sphere.mesh.is_boundary(heh)) continue;
    const auto& p = sphere.mesh.point(sphere.mesh.to_vertex_handle(heh));
    const auto& t = sphere.mesh.texcoord2D(heh);
    corners.insert({static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]),
                    static_cast<float>(t[0]), static_cast<float>(1.0 - t[1])});
  }
  for (std::size_t i = 0; i < positions.size() / 3; ++i) {
    EXPECT_TRUE(corners.count(
        {positions[3 * i], positions[3 * i + 1], positions[3 * i + 2], uvs[2 * i], uvs[2 * i + 1]}))
        << "glTF vertex " << i << " matches no corner";
  }
}

TEST(MeshExport, GltfPositionBoundsAreTheExactFloatExtremes) {
  ScratchDir dir;
  write_gltf(build_surface_mesh(make_torus(12, 8)), MaterialFiles{}, dir / "torus.gltf");
  const GltfFile file = read_gltf_file(dir, "torus");
  const auto positions = file.accessor<float>(file.attribute("POSITION"));
  const auto& accessor =
      file.json["accessors"][static_cast<std::size_t>(file.attribute("POSITION"))];
  for (std::size_t c = 0; c < 3; ++c) {
    float lo = positions[c], hi = positions[c];
    for (std::size_t i = c; i < positions.size(); i += 3) {
      lo = std::min(lo, positions[i]);
      hi = std::max(hi, positions[i]);
    }
    EXPECT_EQ(accessor["min"][c].get<double>(), static_cast<double>(lo));
    EXPECT_EQ(accessor["max"][c].get<double>(), static_cast<double>(hi));
  }
}

// A unit square in z = 0 whose uvs run along +x (or -x when mirrored) and +y.
SurfaceMesh square(bool mirrored) {
  RawMesh raw;
  for (const auto& p :
       {glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(1, 1, 0), glm::dvec3(0, 1, 0)}) {
    raw.add_vertex(p);
  }
  auto uv = [&](double x, double y) { return glm::dvec2(mirrored ? 1.0 - x : x, y); };
  const std::vector<std::uint32_t> a{0, 1, 2}, b{0, 2, 3};
  const std::vector<glm::dvec2> ua{uv(0, 0), uv(1, 0), uv(1, 1)}, ub{uv(0, 0), uv(1, 1), uv(0, 1)};
  raw.add_face(a, ua);
  raw.add_face(b, ub);
  return build_surface_mesh(raw);
}

TEST(MeshExport, GltfTangentsPointAlongPlusUWithHandedness) {
  ScratchDir dir;
  for (const bool mirrored : {false, true}) {
    SCOPED_TRACE(mirrored ? "mirrored" : "plain");
    write_gltf(square(mirrored), MaterialFiles{}, dir / "square.gltf");
    const GltfFile file = read_gltf_file(dir, "square");
    const auto tangents = file.accessor<float>(file.attribute("TANGENT"));
    ASSERT_EQ(tangents.size(), 16u);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_FLOAT_EQ(tangents[4 * i], mirrored ? -1.0f : 1.0f);
      EXPECT_FLOAT_EQ(tangents[4 * i + 1], 0.0f);
      EXPECT_FLOAT_EQ(tangents[4 * i + 2], 0.0f);
      EXPECT_EQ(tangents[4 * i + 3], mirrored ? -1.0f : 1.0f);
    }
  }
}

TEST(MeshExport, GltfMaterialRefersToTheColourAndNormalPngs) {
  ScratchDir dir;
  MaterialFiles material = material_for_texture_set("my set", 0.05f);
  material.ns = 30.0f;
  write_gltf(build_surface_mesh(make_cube()), material, dir / "box.gltf");
  const GltfFile file = read_gltf_file(dir, "box");
  const auto& m = file.json["materials"][0];
  const auto& pbr = m["pbrMetallicRoughness"];
  EXPECT_EQ(pbr["metallicFactor"].get<double>(), 0.0);
  EXPECT_NEAR(pbr["roughnessFactor"].get<double>(), 0.5, 1e-12);  // (2 / 32)^(1/4)
  auto image_of = [&](const nlohmann::json& texture_info) {
    const auto& texture = file.json["textures"][texture_info["index"].get<std::size_t>()];
    return file.json["images"][texture["source"].get<std::size_t>()]["uri"].get<std::string>();
  };
  EXPECT_EQ(image_of(pbr["baseColorTexture"]), "my%20set_basecolor.png");
  EXPECT_EQ(image_of(m["normalTexture"]), "my%20set_normal.png");
  EXPECT_EQ(file.json["buffers"][0]["uri"], "box.bin");
  EXPECT_EQ(file.json["buffers"][0]["byteLength"].get<std::size_t>(), file.bin.size());
  EXPECT_EQ(file.json["asset"]["version"], "2.0");
}

TEST(MeshExport, PlyRoundTripKeepsPositionsFacesAndUvsToFloatPrecision) {
  ScratchDir dir;
  for (const auto& [name, mesh] : generated_meshes()) {
    SCOPED_TRACE(name);
    write_ply(mesh, {}, dir / (name + ".ply"));
    expect_same_surface(mesh, import_mesh(dir / (name + ".ply")), Precision::Float);
  }
}

TEST(MeshExport, PlyColoursAreSrgbEncodedBytesAfterEachVertex) {
  ScratchDir dir;
  const SurfaceMesh mesh = square(false);
  const std::vector<glm::vec3> colors{
      {0.0f, 0.5f, 1.0f}, {0.2158605f, 0.0f, 0.0f}, {1.0f, 1.0f, 1.0f}, {0.001f, 2.0f, -1.0f}};
  write_ply(mesh, colors, dir / "square.ply");
  const std::string bytes = read_file(dir / "square.ply");
  const std::string end = "end_header\n";
  const std::size_t body = bytes.find(end) + end.size();
  const std::string header = bytes.substr(0, body);
  EXPECT_NE(header.find("format binary_little_endian 1.0\n"), std::string::npos);
  EXPECT_NE(header.find("property uchar red\nproperty uchar green\nproperty uchar blue\n"),
            std::string::npos);
  EXPECT_NE(header.find("property list uchar float texcoord\n"), std::string::npos);
  // Vertex records: 6 floats then 3 bytes. sRGB(0.5) = 188, sRGB(0.2158605) = 128,
  // sRGB(0.001) = round(0.01292 * 255) = 3; out-of-range values clamp.
  const std::vector<std::array<int, 3>> expected{
      {0, 188, 255}, {128, 0, 0}, {255, 255, 255}, {3, 255, 0}};
  for (std::size_t v = 0; v < 4; ++v) {
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_EQ(static_cast<unsigned char>(bytes[body + 27 * v + 24 + c]), expected[v][c])
          << "vertex " << v << " channel " << c;
    }
  }
  // The file still reads back as the same surface.
  expect_same_surface(mesh, import_mesh(dir / "square.ply"), Precision::Float);
}

TEST(MeshExport, MeshWithoutUvsExportsWithoutTexcoords) {
  ScratchDir dir;
  RawMesh raw = make_uv_sphere(6, 8);
  raw.corner_uvs.clear();
  const SurfaceMesh mesh = build_surface_mesh(raw);
  write_obj(mesh, MaterialFiles{}, dir / "plain.obj");
  write_gltf(mesh, MaterialFiles{}, dir / "plain.gltf");
  write_ply(mesh, {}, dir / "plain.ply");
  EXPECT_EQ(count_lines_starting(read_file(dir / "plain.obj"), "vt "), 0u);
  for (const char* file : {"plain.obj", "plain.gltf", "plain.ply"}) {
    SCOPED_TRACE(file);
    expect_same_surface(mesh, import_mesh(dir / file),
                        std::string(file) == "plain.obj" ? Precision::Double : Precision::Float);
  }
  EXPECT_FALSE(read_gltf_file(dir, "plain")
                   .json["meshes"][0]["primitives"][0]["attributes"]
                   .contains("TEXCOORD_0"));
}

std::string export_error(const std::function<void()>& action) {
  try {
    action();
  } catch (const core::Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MeshExport, BadInputIsRefusedWithTheReason) {
  ScratchDir dir;
  RawMesh raw = make_uv_sphere(6, 8);
  raw.corner_uvs.clear();
  const SurfaceMesh no_uvs = build_surface_mesh(raw);
  const SurfaceMesh cube = build_surface_mesh(make_cube());
  EXPECT_NE(export_error([&] {
              write_gltf(no_uvs, material_for_texture_set("t", 0.1f), dir / "a.gltf");
            }).find("has no uvs"),
            std::string::npos);
  MaterialFiles bad;
  bad.bump_scale = 0.0f;
  EXPECT_NE(export_error([&] { write_obj(cube, bad, dir / "b.obj"); }).find("bump scale"),
            std::string::npos);
  bad = MaterialFiles{};
  bad.kd = glm::vec3(1.5f);
  EXPECT_NE(export_error([&] { write_obj(cube, bad, dir / "c.obj"); }).find("[0, 1]"),
            std::string::npos);
  const std::vector<glm::vec3> two_colours(2, glm::vec3(0.5f));
  EXPECT_NE(export_error([&] {
              write_ply(cube, two_colours, dir / "d.ply");
            }).find("got 2 vertex colours for a mesh of 8 vertices"),
            std::string::npos);
  EXPECT_NE(export_error([&] {
              write_obj(cube, MaterialFiles{}, dir / "missing" / "e.obj");
            }).find("does not exist"),
            std::string::npos);
  core::StagedFiles staged(dir.path());
  EXPECT_NE(
      export_error([&] { stage_obj(cube, MaterialFiles{}, "sub/dir", staged); }).find("plain"),
      std::string::npos);
  // Nothing was left behind by the refused exports.
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(MeshExport, MtlFlavourNamesParseBackAndUnknownOnesAreRefused) {
  for (const MtlFlavour flavour : {MtlFlavour::blender, MtlFlavour::spec}) {
    EXPECT_EQ(parse_mtl_flavour(mtl_flavour_name(flavour)), flavour);
  }
  const std::string error = export_error([] { parse_mtl_flavour("maya"); });
  EXPECT_NE(error.find("'maya'"), std::string::npos) << error;
  EXPECT_NE(error.find("blender, spec"), std::string::npos) << error;
}

TEST(MeshExport, StagedMeshAndTextureSetLandInOneCommit) {
  ScratchDir dir;
  const SurfaceMesh mesh = build_surface_mesh(make_cube());
  const core::TextureSet set = testing::flat_texture_set("crate", 8);
  const MaterialFiles material = material_for_texture_set(set.name, set.height_amplitude);
  {
    core::StagedFiles staged(dir.path());
    core::stage_texture_set(set, staged);
    stage_obj(mesh, material, "crate", staged);
    stage_gltf(mesh, material, "crate", staged);
    EXPECT_FALSE(std::filesystem::exists(dir / "crate.obj"));
    EXPECT_FALSE(std::filesystem::exists(dir / "crate_basecolor.png"));
    staged.commit();
  }
  for (const char* file :
       {"crate.obj", "crate.mtl", "crate.gltf", "crate.bin", "crate_basecolor.png",
        "crate_height.png", "crate_normal.png", "crate_displacement.exr"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / file)) << file;
  }
  // The MTL's map names are the files the set wrote.
  const std::string mtl = read_file(dir / "crate.mtl");
  EXPECT_NE(mtl.find("map_Bump -bm 1 crate_normal.png"), std::string::npos);

  // An abandoned stage leaves nothing behind.
  ScratchDir other;
  {
    core::StagedFiles staged(other.path());
    stage_ply(mesh, {}, "crate", staged);
  }
  EXPECT_TRUE(std::filesystem::is_empty(other.path()));
}

TEST(MeshExport, SharedSpotMeshesRoundTripInEveryFormat) {
  REQUIRE_SHARED_MESHES();
  ScratchDir dir;
  for (const char* name : {"spot.obj", "spot_quads.obj"}) {
    SCOPED_TRACE(name);
    const SurfaceMesh spot = import_mesh(shared_meshes_dir() / name);
    ASSERT_TRUE(spot.has_uvs);
    const MaterialFiles material = material_for_texture_set("spot", 0.02f);
    write_obj(spot, material, dir / "spot.obj");
    write_gltf(spot, material, dir / "spot.gltf");
    write_ply(spot, {}, dir / "spot.ply");
    expect_same_surface(spot, import_mesh(dir / "spot.obj"), Precision::Double);
    expect_same_surface(spot, import_mesh(dir / "spot.gltf"), Precision::Float, true);
    expect_same_surface(spot, import_mesh(dir / "spot.ply"), Precision::Float);
  }
}

}  // namespace
}  // namespace texgen::surfaces
