#pragma once
// The PLY header: format, elements and their properties, checked against the file size so
// that absurd element counts are refused before anything is allocated for them.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace texgen::surfaces::detail {

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

struct PlyProperty {
  std::string name;
  bool is_list = false;
  PlyType count_type = PlyType::UInt8;  ///< lists only
  PlyType value_type = PlyType::Float32;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  /// Index of the property called `name`, or -1.
  int find(std::string_view name) const;
};

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::size_t body_offset = 0;  ///< first byte after end_header's newline
  std::vector<PlyElement> elements;
  const PlyElement* find(std::string_view name) const;
};

/// Size in bytes of one binary value.
std::size_t ply_type_size(PlyType type);

/// Parses the header at the start of `bytes` and checks it describes a surface (x, y, z
/// vertices and a face list) that the file is large enough to hold.
PlyHeader parse_ply_header(const std::filesystem::path& path, std::string_view bytes);

}  // namespace texgen::surfaces::detail
