// glTF buffer and image uris: data: uris and files beside the glTF load; anything that
// leads elsewhere (absolute, `..`, a scheme) is refused naming the uri, before it is read.

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "io/import_error_of.hpp"
#include "surfaces_test_support.hpp"
#include "texgen/core/error.hpp"
#include "texgen/surfaces/io/import.hpp"

namespace texgen::surfaces {
namespace {

using testing::import_error_of;
using testing::ScratchDir;

// One triangle, (0,0,0) (1,0,0) (0,1,0) as little-endian floats, in base64.
constexpr const char* kTriangleBase64 = "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA";

std::string triangle_gltf(const std::string& buffer_uri, const std::string& images = "") {
  return R"({"asset": {"version": "2.0"},
    "buffers": [{"uri": ")" +
         buffer_uri + R"(", "byteLength": 36}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0)" +
         images + "}";
}

std::string little_endian(std::uint32_t value) {
  std::string out(4, '\0');
  for (std::size_t i = 0; i < 4; ++i) out[i] = static_cast<char>((value >> (8 * i)) & 0xFFu);
  return out;
}

/// A .glb holding only a JSON chunk (padded with spaces, as the format asks).
std::string glb_of(std::string json) {
  while (json.size() % 4 != 0) json += ' ';
  const auto total = static_cast<std::uint32_t>(12 + 8 + json.size());
  return "glTF" + little_endian(2) + little_endian(total) +
         little_endian(static_cast<std::uint32_t>(json.size())) + "JSON" + json;
}

void write(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

TEST(GltfUris, DataUriAndFileBesideTheGltfLoad) {
  ScratchDir dir;
  write(dir / "embedded.gltf",
        triangle_gltf(std::string("data:application/octet-stream;base64,") + kTriangleBase64));
  EXPECT_EQ(read_raw_mesh(dir / "embedded.gltf").face_count(), 1u);

  std::filesystem::create_directories(dir / "buffers");
  std::ofstream bin(dir / "buffers" / "triangle.bin", std::ios::binary);
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  bin.write(reinterpret_cast<const char*>(xyz), sizeof xyz);
  bin.close();
  write(dir / "external.gltf", triangle_gltf("buffers/triangle.bin"));
  EXPECT_EQ(read_raw_mesh(dir / "external.gltf").face_count(), 1u);
  write(dir / "roundabout.gltf", triangle_gltf("buffers/../buffers/triangle.bin"));
  EXPECT_EQ(read_raw_mesh(dir / "roundabout.gltf").face_count(), 1u);
}

TEST(GltfUris, UrisLeadingElsewhereAreRefusedNamingTheUri) {
  ScratchDir dir;
  std::filesystem::create_directories(dir / "model");
  write(dir / "secret.bin", std::string(36, '\0'));  // readable, yet must not be read
  for (const std::string uri :
       {"../secret.bin", "/etc/passwd", "http://example.com/a.bin", "file:///etc/passwd",
        "%2e%2e/secret.bin", "buffers/../../secret.bin", "data:text/plain,hello"}) {
    for (const bool binary : {false, true}) {
      const auto path = dir / "model" / (binary ? "model.glb" : "model.gltf");
      write(path, binary ? glb_of(triangle_gltf(uri)) : triangle_gltf(uri));
      const std::string error = import_error_of(path);
      EXPECT_NE(error.find(path.string()), std::string::npos) << uri << ": " << error;
      EXPECT_NE(error.find("buffer 0 uri '" + uri + "'"), std::string::npos) << error;
      EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    }
  }
}

TEST(GltfUris, ImageUrisAreCheckedToo) {
  ScratchDir dir;
  const std::string buffer = std::string("data:application/octet-stream;base64,") + kTriangleBase64;
  write(dir / "image.gltf", triangle_gltf(buffer, R"(, "images": [{"uri": "../x.png"}])"));
  const std::string error = import_error_of(dir / "image.gltf");
  EXPECT_NE(error.find("image 0 uri '../x.png'"), std::string::npos) << error;
  EXPECT_NE(error.find("outside"), std::string::npos) << error;
  write(dir / "beside.gltf", triangle_gltf(buffer, R"(, "images": [{"uri": "missing.png"}])"));
  EXPECT_EQ(read_raw_mesh(dir / "beside.gltf").face_count(), 1u)
      << "an image beside the file is fine (and not needed for the surface)";
}

}  // namespace
}  // namespace texgen::surfaces
