// Inputs that try to reach outside their folder or promise more than the machine holds:
// each command refuses them with one line naming the file, a non-zero exit, nothing written.

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>

#include "cli_test_support.hpp"
#include "texgen/core/memory_budget.hpp"

namespace texgen::cli {
namespace {

using testing::expect_refused;
using testing::Sandbox;

std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (const char c : bytes) {
    crc ^= static_cast<unsigned char>(c);
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::string big_endian(std::uint32_t value) {
  std::string out(4, '\0');
  for (std::size_t i = 0; i < 4; ++i) out[i] = static_cast<char>((value >> (24 - 8 * i)) & 0xFFu);
  return out;
}

std::string png_chunk(const std::string& type, const std::string& data) {
  return big_endian(static_cast<std::uint32_t>(data.size())) + type + data +
         big_endian(crc32(type + data));
}

/// A PNG whose header declares a width x height RGBA image; its pixel data is a stub, so
/// only a reader that trusts the header before decoding would try to allocate it.
std::string png_declaring(std::uint32_t width, std::uint32_t height) {
  const std::string signature("\x89PNG\r\n\x1a\n", 8);
  const std::string header =
      big_endian(width) + big_endian(height) + std::string("\x08\x06\0\0\0", 5);
  return signature + png_chunk("IHDR", header) + png_chunk("IDAT", std::string("\x78\x9c", 2)) +
         png_chunk("IEND", "");
}

constexpr double kHugeImageBytes = 100000.0 * 100000.0 * 4.0 * 4.0;  // RGBA as float

bool machine_could_hold_the_huge_image() {
  return static_cast<double>(core::machine_memory_bytes()) >= kHugeImageBytes;
}

void expect_memory_refusal(const std::string& line, const std::string& file) {
  EXPECT_NE(line.find(file), std::string::npos) << line;
  EXPECT_NE(line.find("100000x100000"), std::string::npos) << line;
  EXPECT_NE(line.find("149.0 GiB"), std::string::npos) << line;
  EXPECT_NE(line.find("this machine has"), std::string::npos) << line;
}

TEST(CliUntrustedInput, SynthRefusesAnExemplarLargerThanMemoryBeforeDecoding) {
  if (machine_could_hold_the_huge_image()) GTEST_SKIP() << "this machine holds 149 GiB";
  Sandbox sandbox;
  sandbox.write_file("huge.png", png_declaring(100000, 100000));
  expect_memory_refusal(expect_refused(sandbox, "synth huge.png --size 32 -o out"), "huge.png");
}

TEST(CliUntrustedInput, PreviewRefusesMapsAndEnvironmentsLargerThanMemory) {
  if (machine_could_hold_the_huge_image()) GTEST_SKIP() << "this machine holds 149 GiB";
  Sandbox sandbox;
  ASSERT_EQ(sandbox.run("--quiet solid marble --size 16 -o set").exit_code, 0);
  sandbox.write_file("huge.png", png_declaring(100000, 100000));
  expect_memory_refusal(expect_refused(sandbox, "preview set --env huge.png -o a.png"), "huge.png");
  sandbox.write_file("set/marble_basecolor.png", png_declaring(100000, 100000));
  expect_memory_refusal(expect_refused(sandbox, "preview set -o a.png"), "marble_basecolor.png");
}

TEST(CliUntrustedInput, PreviewRefusesAManifestNamingAFileOutsideItsFolder) {
  Sandbox sandbox;
  ASSERT_EQ(sandbox.run("--quiet solid marble --size 16 -o set").exit_code, 0);
  nlohmann::json manifest = testing::read_json(sandbox.work() / "set" / "marble.json");
  manifest["files"]["height"] = "../x.png";
  sandbox.write_file("set/marble.json", manifest.dump(2));
  sandbox.write_file("x.png", testing::read_text(sandbox.work() / "set" / "marble_height.png"));
  const std::string line = expect_refused(sandbox, "preview set -o a.png");
  EXPECT_NE(line.find("'../x.png'"), std::string::npos) << line;
  EXPECT_NE(line.find("outside"), std::string::npos) << line;
}

TEST(CliUntrustedInput, MeshCommandsRefuseGltfUrisOutsideTheFolder) {
  Sandbox sandbox;
  sandbox.write_file("secret.bin", std::string(36, '\0'));
  for (const std::string uri :
       {"../secret.bin", "/etc/passwd", "http://example.com/a.bin", "file:///etc/passwd"}) {
    sandbox.write_file("model.gltf", R"({"asset": {"version": "2.0"},
      "buffers": [{"uri": ")" + uri + R"(", "byteLength": 36}],
      "bufferViews": [{"buffer": 0, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0})");
    const std::string line = expect_refused(sandbox, "mesh info model.gltf");
    EXPECT_NE(line.find("model.gltf"), std::string::npos) << line;
    EXPECT_NE(line.find("'" + uri + "'"), std::string::npos) << line;
  }
}

TEST(CliUntrustedInput, MeshInfoRefusesAPlyHeaderPromisingBillionsOfVertices) {
  Sandbox sandbox;
  sandbox.write_file("huge.ply",
                     "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\n"
                     "property float y\nproperty float z\nelement face 1\n"
                     "property list uchar int vertex_indices\nend_header\n0 0 0\n3 0 0 0\n");
  const std::string line = expect_refused(sandbox, "mesh info huge.ply");
  EXPECT_NE(line.find("huge.ply"), std::string::npos) << line;
  EXPECT_NE(line.find("4000000000"), std::string::npos) << line;
}

}  // namespace
}  // namespace texgen::cli
