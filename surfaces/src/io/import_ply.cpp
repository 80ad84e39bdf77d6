// PLY, ASCII and binary (either byte order): vertex x, y, z with optional u/v, s/t or
// texture_u/texture_v; face vertex_indices (or vertex_index) with an optional per-corner
// texcoord list. Other elements and properties are read and skipped. Own reader: OpenMesh's
// repeats the last face when an ASCII file ends early and turns a 'nan' into empty faces.

#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/import_text.hpp"
#include "io/mesh_readers.hpp"
#include "io/ply_header.hpp"

namespace texgen::surfaces::detail {

namespace {

std::string number_text(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  return std::to_string(v);
}

// Sequential access to the body, ASCII or binary, with every read checked.
class PlyBody {
 public:
  PlyBody(const std::filesystem::path& path, std::string_view body, PlyFormat format)
      : path_(path), body_(body), format_(format), tokens_(body) {}

  /// Where reading stands, for messages ("vertex 12", "face 3").
  std::string location;

  double value(PlyType type) {
    return format_ == PlyFormat::Ascii ? ascii_value() : binary_value(type);
  }

  std::uint64_t count(PlyType type) {
    const double v = value(type);
    // 2^64 and beyond (an ASCII "1e30") do not convert to a count: refuse before the cast.
    if (!(v >= 0.0 && v < 18446744073709551616.0) || v != std::floor(v)) {
      fail(path_, location + ": list length " + number_text(v) + " is not a count");
    }
    return static_cast<std::uint64_t>(v);
  }

  std::size_t remaining_bytes() const {
    return body_.size() - (format_ == PlyFormat::Ascii ? tokens_.position() : offset_);
  }

 private:
  [[noreturn]] void truncated() const { fail(path_, "truncated: the file ends in " + location); }

  double ascii_value() {
    const auto token = tokens_.next();
    if (!token) truncated();
    const auto v = parse_double(*token);
    if (!v) fail(path_, location + ": " + quote(*token) + " is not a number");
    return *v;
  }

  template <typename T>
  T load() {
    if (body_.size() - offset_ < sizeof(T)) truncated();
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, body_.data() + offset_, sizeof(T));
    offset_ += sizeof(T);
    const bool big = format_ == PlyFormat::BinaryBigEndian;
    if (big != (std::endian::native == std::endian::big)) {
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
    }
    T out;
    std::memcpy(&out, raw, sizeof(T));
    return out;
  }

  double binary_value(PlyType type) {
    switch (type) {
      case PlyType::Int8:
        return load<std::int8_t>();
      case PlyType::UInt8:
        return load<std::uint8_t>();
      case PlyType::Int16:
        return load<std::int16_t>();
      case PlyType::UInt16:
        return load<std::uint16_t>();
      case PlyType::Int32:
        return load<std::int32_t>();
      case PlyType::UInt32:
        return load<std::uint32_t>();
      case PlyType::Float32:
        return static_cast<double>(load<float>());
      case PlyType::Float64:
        return load<double>();
    }
    return 0.0;
  }

  const std::filesystem::path& path_;
  std::string_view body_;
  PlyFormat format_;
  std::size_t offset_ = 0;
  // ASCII: the body is one stream of whitespace-separated values (newlines included).
  class Stream {
   public:
    explicit Stream(std::string_view text) : text_(text) {}
    std::optional<std::string_view> next() {
      std::size_t i = position_;
      while (i < text_.size() && std::isspace(static_cast<unsigned char>(text_[i]))) ++i;
      if (i == text_.size()) return std::nullopt;
      std::size_t j = i;
      while (j < text_.size() && !std::isspace(static_cast<unsigned char>(text_[j]))) ++j;
      position_ = j;
      return text_.substr(i, j - i);
    }
    std::size_t position() const { return position_; }

   private:
    std::string_view text_;
    std::size_t position_ = 0;
  } tokens_;
};

// Which properties of an element matter; -1 when absent.
struct VertexLayout {
  int x, y, z, u = -1, v = -1;
  explicit VertexLayout(const PlyElement& e) : x(e.find("x")), y(e.find("y")), z(e.find("z")) {
    for (const auto& [un, vn] :
         {std::pair{"u", "v"}, std::pair{"s", "t"}, std::pair{"texture_u", "texture_v"},
          std::pair{"texture_s", "texture_t"}}) {
      if (u < 0 && e.find(un) >= 0 && e.find(vn) >= 0) {
        u = e.find(un);
        v = e.find(vn);
      }
    }
  }
};

class PlyReader {
 public:
  PlyReader(const std::filesystem::path& path, const PlyHeader& header, std::string_view bytes)
      : path_(path),
        header_(header),
        body_(path, bytes.substr(header.body_offset), header.format) {}

  RawMesh read() {
    for (const PlyElement& element : header_.elements) {
      if (element.name == "vertex") {
        read_vertices(element);
      } else if (element.name == "face") {
        read_faces(element);
      } else {
        skip(element);
      }
    }
    return std::move(mesh_);
  }

 private:
  void read_vertices(const PlyElement& element) {
    const VertexLayout layout(element);
    const bool has_uvs = layout.u >= 0 && layout.v >= 0;
    std::vector<double> values(element.properties.size());
    for (std::uint64_t i = 0; i < element.count; ++i) {
      body_.location = "vertex " + std::to_string(i) + " of " + std::to_string(element.count);
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        values[p] = read_property(element.properties[p]);
      }
      mesh_.add_vertex({values[static_cast<std::size_t>(layout.x)],
                        values[static_cast<std::size_t>(layout.y)],
                        values[static_cast<std::size_t>(layout.z)]});
      if (has_uvs) {
        vertex_uvs_.emplace_back(values[static_cast<std::size_t>(layout.u)],
                                 values[static_cast<std::size_t>(layout.v)]);
      }
    }
  }

  void read_faces(const PlyElement& element) {
    const int indices = element.find("vertex_indices") >= 0 ? element.find("vertex_indices")
                                                            : element.find("vertex_index");
    const int texcoords = element.find("texcoord");
    const std::size_t n_vertices = mesh_.positions.size();
    std::vector<std::uint32_t> face;
    std::vector<glm::dvec2> uvs;
    std::vector<double> list;
    for (std::uint64_t f = 0; f < element.count; ++f) {
      body_.location = "face " + std::to_string(f) + " of " + std::to_string(element.count);
      face.clear();
      uvs.clear();
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const PlyProperty& property = element.properties[p];
        if (static_cast<int>(p) == indices) {
          read_list(property, list);
          if (list.size() < 3) {
            fail(path_, body_.location + " has " + std::to_string(list.size()) +
                            " corner(s); a face needs at least 3");
          }
          for (const double index : list) {
            if (!(index >= 0.0 && index < static_cast<double>(n_vertices))) {
              fail(path_, body_.location + " uses vertex " + number_text(index) +
                              " but the file has " + std::to_string(n_vertices) +
                              " vertices (PLY counts from 0)");
            }
            face.push_back(static_cast<std::uint32_t>(index));
          }
        } else if (static_cast<int>(p) == texcoords && property.is_list) {
          read_list(property, list);
          for (std::size_t k = 0; k + 1 < list.size(); k += 2)
            uvs.emplace_back(list[k], list[k + 1]);
        } else {
          read_property(property);
        }
      }
      if (!uvs.empty() && uvs.size() != face.size()) {
        fail(path_, body_.location + " has " + std::to_string(face.size()) + " corners but " +
                        std::to_string(uvs.size()) + " texture coordinates");
      }
      if (uvs.empty() && !vertex_uvs_.empty()) {
        for (const std::uint32_t v : face) uvs.push_back(vertex_uvs_[v]);
      }
      mesh_.add_face(face, uvs);
    }
  }

  void skip(const PlyElement& element) {
    if (element.properties.empty()) return;  // nothing to read, however large its count
    std::vector<double> list;
    for (std::uint64_t i = 0; i < element.count; ++i) {
      body_.location =
          element.name + " " + std::to_string(i) + " of " + std::to_string(element.count);
      for (const PlyProperty& property : element.properties) {
        if (property.is_list) {
          read_list(property, list);
        } else {
          read_property(property);
        }
      }
    }
  }

  double read_property(const PlyProperty& property) {
    if (!property.is_list) return body_.value(property.value_type);
    std::vector<double> ignored;
    read_list(property, ignored);
    return 0.0;
  }

  void read_list(const PlyProperty& property, std::vector<double>& out) {
    const std::uint64_t n = body_.count(property.count_type);
    // Each value takes at least one byte: a longer list cannot fit in the rest of the file.
    if (n > body_.remaining_bytes() + 1)
      fail(path_, "truncated: the file ends in " + body_.location);
    out.resize(static_cast<std::size_t>(n));
    for (double& v : out) v = body_.value(property.value_type);
  }

  const std::filesystem::path& path_;
  const PlyHeader& header_;
  PlyBody body_;
  RawMesh mesh_;
  std::vector<glm::dvec2> vertex_uvs_;
};

}  // namespace

RawMesh read_ply(const std::filesystem::path& path) {
  const std::string bytes = read_file_bytes(path);
  if (bytes.empty()) fail(path, "the file is empty");
  const PlyHeader header = parse_ply_header(path, bytes);
  RawMesh mesh = PlyReader(path, header, bytes).read();
  mesh.source = path.string();
  mesh.format = "ply";
  return mesh;
}

}  // namespace texgen::surfaces::detail
