// Regression tests of the mesh readers' findings (tests/fuzz, docs/reliability.md): each
// input that crashed a reader, tripped a sanitizer or made it slow, now read or refused.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include "io/import_error_of.hpp"
#include "surfaces_test_support.hpp"
#include "texgen/surfaces/io/import.hpp"
#include "texgen/surfaces/mesh/info.hpp"

namespace texgen::surfaces {
namespace {

using testing::import_error_of;
using testing::ScratchDir;

std::filesystem::path write(const ScratchDir& dir, const std::string& name,
                            const std::string& bytes) {
  const auto path = dir / name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

const std::string kPlyTriangleHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\n";

// Fuzzer finding (mesh_ply_fuzz, 2026-12-22, after 118,806 executions): "end_header" followed
// by a vertical tab and more text on the same line, no newline after it: the body offset ran
// past the end of the file and substr threw std::out_of_range (not a core::Error: a crash).
TEST(ReaderFindings, PlyEndHeaderFollowedByTextOnItsLineIsRefused) {
  ScratchDir dir;
  const auto path = write(dir, "end_header_vt.ply",
                          "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                          "property float y\nproperty float z\nelement face 1\n"
                          "property list uchar int vertex_indices\nend_header\v0t v");
  EXPECT_NE(import_error_of(path).find("alone on its line"), std::string::npos)
      << import_error_of(path);
}

// The same header ending the file right after "end_header" (no newline, no body): refused as
// a truncated body, not read past the end.
TEST(ReaderFindings, PlyEndingRightAfterEndHeaderIsRefusedAsTruncated) {
  ScratchDir dir;
  const auto path = write(dir, "end_header_eof.ply", kPlyTriangleHeader + "end_header");
  EXPECT_NE(import_error_of(path), "(no error)");
}

// Review finding: an ASCII list length of 2^64 or more was cast to an integer (undefined).
TEST(ReaderFindings, PlyListLengthPast64BitsIsNotACount) {
  ScratchDir dir;
  const auto path = write(dir, "long_list.ply",
                          kPlyTriangleHeader + "end_header\n0 0 0\n1 0 0\n0 1 0\n1e30 0 1 2\n");
  EXPECT_NE(import_error_of(path).find("is not a count"), std::string::npos)
      << import_error_of(path);
}

// Review finding: a second 'vertex' element without x, y, z was read at property index -1.
TEST(ReaderFindings, PlyWithTwoVertexElementsIsRefused) {
  ScratchDir dir;
  const auto path = write(dir, "two_vertex_elements.ply",
                          kPlyTriangleHeader +
                              "element vertex 1\nproperty float w\nend_header\n0 0 0\n1 0 0\n"
                              "0 1 0\n3 0 1 2\n5\n");
  EXPECT_NE(import_error_of(path).find("declares 2 'vertex' elements"), std::string::npos)
      << import_error_of(path);
}

// Review finding: an element without properties was "read" once per declared instance, so
// a 200-byte file declaring 2^63 of them kept the reader busy for centuries.
TEST(ReaderFindings, PlyElementWithoutPropertiesIsSkippedWhateverItsCount) {
  ScratchDir dir;
  const auto path = write(dir, "empty_element.ply",
                          kPlyTriangleHeader +
                              "element nothing 9223372036854775807\nend_header\n0 0 0\n1 0 0\n"
                              "0 1 0\n3 0 1 2\n");
  EXPECT_EQ(inspect(read_raw_mesh(path)).faces, 1u);
}

// Scaling finding: a convex polygon was ear-clipped in quadratic time (every ear tested
// against every corner); it is the fan from corner 0, as before, now in linear time.
TEST(ReaderFindings, LargeConvexPolygonIsTheFanFromCornerZero) {
  ScratchDir dir;
  constexpr int kCorners = 20000;
  std::string obj;
  for (int k = 0; k < kCorners; ++k) {
    const double a = 2.0 * M_PI * k / kCorners;
    char line[80];  // full precision: 6 decimals would make neighbouring corners collinear
    std::snprintf(line, sizeof line, "v %.17g %.17g 0\n", std::cos(a), std::sin(a));
    obj += line;
  }
  obj += "f";
  for (int k = 1; k <= kCorners; ++k) obj += " " + std::to_string(k);
  const SurfaceMesh mesh = import_mesh(write(dir, "disc.obj", obj + "\n"));
  EXPECT_EQ(mesh.mesh.n_faces(), static_cast<std::size_t>(kCorners - 2));
  std::size_t at_corner_zero = 0;
  for (const auto fh : mesh.mesh.faces()) {
    for (const auto vh : mesh.mesh.fv_range(fh)) at_corner_zero += vh.idx() == 0 ? 1 : 0;
  }
  EXPECT_EQ(at_corner_zero, mesh.mesh.n_faces());
}

// Scaling finding (tests/fuzz/scaling.py): 256 KiB of nested arrays in a glTF's extras
// overflowed the stack inside tinygltf, which converts the JSON recursively (a crash, not an
// error); nesting deeper than 256 levels is refused before tinygltf reads the file, for
// .gltf and .glb alike.
TEST(ReaderFindings, GltfNestedDeeperThanTinygltfCanRecurseIsRefused) {
  ScratchDir dir;
  constexpr int kDepth = 131072;
  const std::string json = R"({"asset":{"version":"2.0"},"extras":)" + std::string(kDepth, '[') +
                           std::string(kDepth, ']') + "}";
  const std::string gltf = import_error_of(write(dir, "deep.gltf", json));
  EXPECT_NE(gltf.find("deep.gltf"), std::string::npos) << gltf;
  EXPECT_NE(gltf.find("nests 131073 levels"), std::string::npos) << gltf;
  std::string glb = "glTF";
  const auto put_u32 = [&glb](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) glb += static_cast<char>((v >> (8 * i)) & 0xFF);
  };
  const std::string padded = json + std::string((4 - json.size() % 4) % 4, ' ');
  put_u32(2);
  put_u32(static_cast<std::uint32_t>(12 + 8 + padded.size()));
  put_u32(static_cast<std::uint32_t>(padded.size()));
  put_u32(0x4E4F534A);  // "JSON"
  EXPECT_NE(import_error_of(write(dir, "deep.glb", glb + padded)).find("levels deep"),
            std::string::npos);
  // Brackets in strings are text, and ordinary nesting is read on.
  EXPECT_EQ(import_error_of(write(dir, "text.gltf",
                                  R"({"asset":{"version":"2.0"},"extras":")" +
                                      std::string(kDepth, '[') + R"("})"))
                .find("levels deep"),
            std::string::npos);
}

// Scaling: a concave polygon was ear-clipped with every ear tested against every corner
// (0.78 s for this comb of 20,003 corners, four times that at twice the corners); ears are
// now tested against the reflex corners in their box only. A comb on one long side needs
// long, thin triangles: each must still be whole, counter-clockwise and inside the outline.
TEST(ReaderFindings, LargeConcaveCombIsTriangulatedInsideItsOutline) {
  ScratchDir dir;
  constexpr int kTeeth = 10000;  // corners: the two of the base, then 2 * kTeeth + 1 on top
  std::string obj = "v 0 0 0\nv " + std::to_string(kTeeth) + " 0 0\n";
  for (int i = 2 * kTeeth; i >= 0; --i) {
    obj += "v " + std::to_string(i / 2) + (i % 2 == 1 ? ".5" : "") + (i % 2 == 1 ? " 10" : " 1") +
           " 0\n";
  }
  const int corners = 2 * kTeeth + 3;
  obj += "f";
  for (int k = 1; k <= corners; ++k) obj += " " + std::to_string(k);
  const SurfaceMesh mesh = import_mesh(write(dir, "comb.obj", obj + "\n"));
  ASSERT_EQ(mesh.mesh.n_faces(), static_cast<std::size_t>(corners - 2));
  double area = 0.0;
  std::size_t turned_over = 0;
  for (const auto fh : mesh.mesh.faces()) {
    std::array<TriMesh::Point, 3> p;
    std::size_t i = 0;
    for (const auto vh : mesh.mesh.fv_range(fh)) p[i++] = mesh.mesh.point(vh);
    const double twice =
        (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
    turned_over += twice > 0.0 ? 0 : 1;
    area += 0.5 * twice;
  }
  EXPECT_EQ(turned_over, 0u);
  EXPECT_NEAR(area, kTeeth * (1.0 + 4.5), 1e-6);  // the base strip and a triangle a tooth
}

}  // namespace
}  // namespace texgen::surfaces
