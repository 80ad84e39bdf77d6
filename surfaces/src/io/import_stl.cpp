// STL through OpenMesh IO. A binary STL states its triangle count, so its size is known:
// a file that is neither that size nor ASCII ('solid ...') is refused before reading.

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

#include "io/import_text.hpp"
#include "io/mesh_readers.hpp"
#include "io/openmesh_raw_importer.hpp"

namespace texgen::surfaces::detail {

namespace {

void check_stl(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open the file for reading");
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0, std::ios::beg);
  if (size == 0) fail(path, "the file is empty");
  std::array<char, 84> head{};
  in.read(head.data(), static_cast<std::streamsize>(std::min<std::uint64_t>(size, 84)));
  if (size >= 84) {
    std::uint32_t triangles = 0;  // little-endian in the file
    for (int i = 3; i >= 0; --i) {
      triangles =
          (triangles << 8) | static_cast<unsigned char>(head[80 + static_cast<std::size_t>(i)]);
    }
    const std::uint64_t binary_size = 84 + 50 * std::uint64_t{triangles};
    if (binary_size == size) return;  // binary STL
    std::string_view start(head.data(), 84);
    const auto first = start.find_first_not_of(" \t\r\n");
    if (first != std::string_view::npos && start.substr(first).starts_with("solid")) return;
    fail(path, "not a valid STL file: as binary STL its header promises " +
                   std::to_string(triangles) + " triangles (" + std::to_string(binary_size) +
                   " bytes) but the file has " + std::to_string(size) +
                   " bytes (truncated?), and it does not start with 'solid' (ASCII STL)");
  }
  std::string_view start(head.data(), static_cast<std::size_t>(size));
  const auto first = start.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos || !start.substr(first).starts_with("solid")) {
    fail(path, "not a valid STL file: too short for binary STL and not ASCII STL ('solid')");
  }
}

}  // namespace

RawMesh read_stl(const std::filesystem::path& path) {
  check_stl(path);
  RawMeshImporter importer;
  read_with_openmesh(path, importer);
  RawMesh mesh = importer.take_mesh();
  mesh.source = path.string();
  mesh.format = "stl";
  return mesh;
}

}  // namespace texgen::surfaces::detail
