#include "io/ply_header.hpp"

#include <algorithm>
#include <optional>
#include <string>

#include "io/import_text.hpp"

namespace texgen::surfaces::detail {

namespace {

std::optional<PlyType> parse_type(std::string_view name) {
  if (name == "char" || name == "int8") return PlyType::Int8;
  if (name == "uchar" || name == "uint8") return PlyType::UInt8;
  if (name == "short" || name == "int16") return PlyType::Int16;
  if (name == "ushort" || name == "uint16") return PlyType::UInt16;
  if (name == "int" || name == "int32") return PlyType::Int32;
  if (name == "uint" || name == "uint32") return PlyType::UInt32;
  if (name == "float" || name == "float32") return PlyType::Float32;
  if (name == "double" || name == "float64") return PlyType::Float64;
  return std::nullopt;
}

// Fewest bytes one element can take: ASCII values are at least a digit and a separator,
// binary lists at least their length field.
long double minimum_element_bytes(const PlyElement& element, PlyFormat format) {
  long double bytes = 0.0L;
  for (const PlyProperty& p : element.properties) {
    if (format == PlyFormat::Ascii) {
      bytes += 2.0L;
    } else {
      bytes += static_cast<long double>(ply_type_size(p.is_list ? p.count_type : p.value_type));
    }
  }
  return bytes;
}

void check_surface(const std::filesystem::path& path, const PlyHeader& header,
                   std::size_t file_size) {
  for (const char* name : {"vertex", "face"}) {
    const auto n = std::count_if(header.elements.begin(), header.elements.end(),
                                 [&](const PlyElement& e) { return e.name == name; });
    if (n > 1) {
      fail(path, "the PLY header declares " + std::to_string(n) + " '" + name +
                     "' elements; a mesh has one of each");
    }
  }
  const PlyElement* vertex = header.find("vertex");
  if (vertex == nullptr) fail(path, "the PLY header declares no 'vertex' element");
  for (const char* axis : {"x", "y", "z"}) {
    const int p = vertex->find(axis);
    if (p < 0 || vertex->properties[static_cast<std::size_t>(p)].is_list) {
      fail(path, "the PLY vertex element needs scalar x, y and z properties");
    }
  }
  const PlyElement* face = header.find("face");
  if (face == nullptr || face->count == 0) {
    fail(path, "no faces: the PLY file declares no face element (a point cloud?)");
  }
  const int list =
      face->find("vertex_indices") >= 0 ? face->find("vertex_indices") : face->find("vertex_index");
  if (list < 0 || !face->properties[static_cast<std::size_t>(list)].is_list) {
    fail(path, "the PLY face element has no vertex_indices list");
  }
  long double minimum = 0.0L;
  for (const PlyElement& e : header.elements) {
    minimum += minimum_element_bytes(e, header.format) * static_cast<long double>(e.count);
  }
  if (header.format == PlyFormat::Ascii && minimum > 0.0L) minimum -= 1.0L;  // last newline
  const auto body = static_cast<long double>(file_size - header.body_offset);
  if (minimum > body) {
    fail(path, "truncated or bad header: it declares " + std::to_string(vertex->count) +
                   " vertices and " + std::to_string(face->count) + " faces, which need at least " +
                   std::to_string(static_cast<std::uint64_t>(minimum)) + " bytes, but only " +
                   std::to_string(static_cast<std::uint64_t>(body)) + " follow the header");
  }
}

}  // namespace

int PlyElement::find(std::string_view property) const {
  for (std::size_t i = 0; i < properties.size(); ++i) {
    if (properties[i].name == property) return static_cast<int>(i);
  }
  return -1;
}

const PlyElement* PlyHeader::find(std::string_view name) const {
  for (const PlyElement& e : elements) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

std::size_t ply_type_size(PlyType type) {
  switch (type) {
    case PlyType::Int8:
    case PlyType::UInt8:
      return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
      return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
      return 4;
    case PlyType::Float64:
      return 8;
  }
  return 0;
}

PlyHeader parse_ply_header(const std::filesystem::path& path, std::string_view bytes) {
  LineReader lines(bytes);
  const auto magic = lines.next();
  if (!magic || *magic != "ply") fail(path, "not a PLY file: it does not start with 'ply'");
  PlyHeader header;
  bool has_format = false;
  // A real header is a few hundred bytes; stop looking well before binary data misleads us.
  constexpr std::size_t kMaxHeaderLines = 10000;
  while (const auto line = lines.next()) {
    if (lines.line_number() > kMaxHeaderLines) break;
    const std::string where = "header line " + std::to_string(lines.line_number()) + ": ";
    Tokens tokens(*line);
    const auto keyword = tokens.next();
    if (!keyword || *keyword == "comment" || *keyword == "obj_info") continue;
    if (*keyword == "end_header") {
      if (!has_format) fail(path, "the PLY header has no 'format' line");
      // Nothing may follow on that line (a stray control byte such as \v is a token
      // separator, so the body would otherwise start inside this "line").
      if (tokens.next()) fail(path, where + "'end_header' must be alone on its line");
      header.body_offset = static_cast<std::size_t>(line->data() + line->size() - bytes.data());
      if (header.body_offset < bytes.size() && bytes[header.body_offset] == '\r') {
        ++header.body_offset;
      }
      // The newline (a file may end right after end_header, with no newline).
      header.body_offset = std::min(header.body_offset + 1, bytes.size());
      check_surface(path, header, bytes.size());
      return header;
    }
    if (*keyword == "format") {
      const auto kind = tokens.next().value_or("");
      if (kind == "ascii") {
        header.format = PlyFormat::Ascii;
      } else if (kind == "binary_little_endian") {
        header.format = PlyFormat::BinaryLittleEndian;
      } else if (kind == "binary_big_endian") {
        header.format = PlyFormat::BinaryBigEndian;
      } else {
        fail(path, where + "unknown format " + quote(kind) +
                       " (ascii, binary_little_endian or binary_big_endian)");
      }
      has_format = true;
    } else if (*keyword == "element") {
      const auto name = tokens.next();
      const auto count = parse_int(tokens.next().value_or(""));
      if (!name || !count || *count < 0) fail(path, where + "expected 'element <name> <count>'");
      header.elements.push_back({std::string(*name), static_cast<std::uint64_t>(*count), {}});
    } else if (*keyword == "property") {
      if (header.elements.empty()) fail(path, where + "property before any element");
      PlyProperty property;
      const auto type = tokens.next().value_or("");
      if (type == "list") {
        const auto count_type = parse_type(tokens.next().value_or(""));
        const auto value_type = parse_type(tokens.next().value_or(""));
        const auto name = tokens.next();
        if (!count_type || !value_type || !name) {
          fail(path, where + "expected 'property list <count type> <value type> <name>'");
        }
        property = {std::string(*name), true, *count_type, *value_type};
      } else {
        const auto value_type = parse_type(type);
        const auto name = tokens.next();
        if (!value_type || !name) fail(path, where + "expected 'property <type> <name>'");
        property = {std::string(*name), false, PlyType::UInt8, *value_type};
      }
      header.elements.back().properties.push_back(std::move(property));
    } else {
      fail(path, where + "unknown header keyword " + quote(*keyword) +
                     " (is the 'end_header' line missing?)");
    }
  }
  fail(path, "the PLY header has no 'end_header' line (truncated?)");
}

}  // namespace texgen::surfaces::detail
