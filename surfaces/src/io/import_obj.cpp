// Wavefront OBJ: v, vt and f records (f with v, v/t, v//n or v/t/n corners, negative
// indices relative to the records so far); other records are ignored.

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "io/import_text.hpp"
#include "io/mesh_readers.hpp"

namespace texgen::surfaces::detail {

namespace {

struct ObjCorner {
  std::int64_t vertex = 0;    // 1-based after resolving negatives
  std::int64_t texcoord = 0;  // 1-based, 0 = none
};

struct ObjFace {
  std::size_t first_corner = 0;
  std::size_t corners = 0;
  std::size_t line = 0;
};

class ObjParser {
 public:
  explicit ObjParser(const std::filesystem::path& path) : path_(path) {}

  RawMesh parse(std::string_view text) {
    if (text.find('\0') != std::string_view::npos) {
      fail(path_, "contains binary data (NUL bytes); an OBJ file is text");
    }
    LineReader lines(text);
    std::string joined;
    while (auto line = lines.next()) {
      line_ = lines.line_number();
      std::string_view record = *line;
      // A trailing backslash continues the record on the next line.
      if (!record.empty() && record.back() == '\\') {
        joined.assign(record.substr(0, record.size() - 1));
        while (const auto more = lines.next()) {
          joined += ' ';
          if (!more->empty() && more->back() == '\\') {
            joined.append(more->substr(0, more->size() - 1));
            continue;
          }
          joined.append(*more);
          break;
        }
        record = joined;
      }
      parse_record(record);
    }
    return finish();
  }

 private:
  [[noreturn]] void fail_here(const std::string& why) const {
    fail(path_, "line " + std::to_string(line_) + ": " + why);
  }

  void parse_record(std::string_view record) {
    if (const auto hash = record.find('#'); hash != std::string_view::npos) {
      record = record.substr(0, hash);
    }
    Tokens tokens(record);
    const auto keyword = tokens.next();
    if (!keyword) return;
    if (*keyword == "v") {
      mesh_.positions.push_back(read_numbers<3>(tokens, 3, "vertex 'v x y z'"));
    } else if (*keyword == "vt") {
      const auto uv = read_numbers<2>(tokens, 1, "texture coordinate 'vt u [v]'");
      texcoords_.emplace_back(uv.x, uv.y);
    } else if (*keyword == "f") {
      parse_face(tokens);
    }
    // vn, vp, o, g, s, usemtl, mtllib, l, p, ...: not needed for the surface.
  }

  template <int N>
  glm::vec<N, double> read_numbers(Tokens& tokens, int required, const char* what) {
    glm::vec<N, double> out(0.0);
    int count = 0;
    while (count < N) {
      const auto token = tokens.next();
      if (!token) break;
      const auto value = parse_double(*token);
      if (!value) fail_here(quote(*token) + " is not a number in a " + what + " record");
      out[count++] = *value;
    }
    if (count < required) {
      fail_here(std::string(what) + " needs " + std::to_string(required) + " numbers, found " +
                std::to_string(count));
    }
    return out;
  }

  std::int64_t resolve(std::string_view text, std::size_t defined, const char* what) {
    const auto value = parse_int(text);
    if (!value) fail_here("face corner " + quote(text) + " is not an index");
    if (*value == 0) fail_here(std::string("face ") + what + " index 0 (OBJ counts from 1)");
    if (*value > 0) return *value;  // may refer forward; checked in finish()
    const std::int64_t resolved = static_cast<std::int64_t>(defined) + *value + 1;
    if (resolved < 1) {
      fail_here(std::string("relative face ") + what + " index " + std::to_string(*value) +
                " reaches before the first " + what + " (only " + std::to_string(defined) +
                " so far)");
    }
    return resolved;
  }

  void parse_face(Tokens& tokens) {
    ObjFace face{corners_.size(), 0, line_};
    while (const auto token = tokens.next()) {
      const std::string_view t = *token;
      const std::size_t slash = t.find('/');
      ObjCorner corner;
      corner.vertex = resolve(t.substr(0, slash), mesh_.positions.size(), "vertex");
      if (slash != std::string_view::npos) {
        const std::string_view rest = t.substr(slash + 1);
        const std::string_view tex = rest.substr(0, rest.find('/'));
        if (!tex.empty()) corner.texcoord = resolve(tex, texcoords_.size(), "texture");
      }
      corners_.push_back(corner);
      ++face.corners;
    }
    if (face.corners < 3) {
      fail_here("face has " + std::to_string(face.corners) +
                " corner(s); a face needs at least 3 (truncated file?)");
    }
    faces_.push_back(face);
  }

  RawMesh finish() {
    const auto n_positions = static_cast<std::int64_t>(mesh_.positions.size());
    const auto n_texcoords = static_cast<std::int64_t>(texcoords_.size());
    bool any_uvs = false;
    for (const ObjFace& face : faces_) {
      bool all_uvs = true;
      for (std::size_t k = 0; k < face.corners; ++k) {
        const ObjCorner& c = corners_[face.first_corner + k];
        line_ = face.line;
        if (c.vertex > n_positions) {
          fail_here("face uses vertex " + std::to_string(c.vertex) + " but the file has only " +
                    std::to_string(n_positions) + " vertices");
        }
        if (c.texcoord > n_texcoords) {
          fail_here("face uses texture coordinate " + std::to_string(c.texcoord) +
                    " but the file has only " + std::to_string(n_texcoords));
        }
        all_uvs = all_uvs && c.texcoord > 0;
      }
      any_uvs = any_uvs || all_uvs;
    }
    std::vector<std::uint32_t> vertices;
    std::vector<glm::dvec2> uvs;
    for (const ObjFace& face : faces_) {
      vertices.clear();
      uvs.clear();
      bool all_uvs = true;
      for (std::size_t k = 0; k < face.corners; ++k) {
        const ObjCorner& c = corners_[face.first_corner + k];
        vertices.push_back(static_cast<std::uint32_t>(c.vertex - 1));
        all_uvs = all_uvs && c.texcoord > 0;
        uvs.push_back(c.texcoord > 0 ? texcoords_[static_cast<std::size_t>(c.texcoord - 1)]
                                     : glm::dvec2(0.0));
      }
      // Faces without texture indices in a textured file get (0, 0) corners.
      if (any_uvs && !all_uvs) std::fill(uvs.begin(), uvs.end(), glm::dvec2(0.0));
      if (any_uvs) {
        mesh_.add_face(vertices, uvs);
      } else {
        mesh_.add_face(vertices);
      }
    }
    return std::move(mesh_);
  }

  const std::filesystem::path& path_;
  std::size_t line_ = 0;
  RawMesh mesh_;
  std::vector<glm::dvec2> texcoords_;
  std::vector<ObjCorner> corners_;
  std::vector<ObjFace> faces_;
};

}  // namespace

RawMesh read_obj(const std::filesystem::path& path) {
  const std::string text = read_file_bytes(path);
  RawMesh mesh = ObjParser(path).parse(text);
  mesh.source = path.string();
  mesh.format = "obj";
  return mesh;
}

}  // namespace texgen::surfaces::detail
