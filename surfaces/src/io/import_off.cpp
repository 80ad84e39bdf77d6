// ASCII OFF: "[ST][C][N]OFF", counts "V F E", V vertex lines "x y z [normal] [colour] [s t]",
// F face lines "n i1 .. in [colour]". '#' starts a comment anywhere.

#include <cstdint>
#include <string>
#include <vector>

#include "io/import_text.hpp"
#include "io/mesh_readers.hpp"

namespace texgen::surfaces::detail {

namespace {

class OffParser {
 public:
  OffParser(const std::filesystem::path& path, std::string_view text)
      : path_(path), text_(text), lines_(text) {}

  RawMesh parse() {
    if (!has_content(text_)) fail(path_, "the file is empty (no OFF header)");
    Tokens header = next_content_line("the OFF header");
    const std::string_view keyword = *header.next();
    parse_keyword(keyword);
    read_counts(header);

    RawMesh mesh;
    mesh.positions.reserve(n_vertices_);
    std::vector<glm::dvec2> vertex_uvs;
    for (std::size_t i = 0; i < n_vertices_; ++i) {
      Tokens tokens = next_content_line("vertex " + std::to_string(i));
      const std::size_t n_tokens = tokens.remaining();
      glm::dvec3 p(0.0);
      for (int axis = 0; axis < 3; ++axis) p[axis] = number(tokens, "a vertex coordinate");
      mesh.positions.push_back(p);
      if (has_texcoords_) {
        if (n_tokens < 5) fail_here("an ST vertex needs 'x y z ... s t'");
        for (std::size_t skip = 3; skip + 2 < n_tokens; ++skip) tokens.next();
        const double s = number(tokens, "a texture coordinate");
        const double t = number(tokens, "a texture coordinate");
        vertex_uvs.emplace_back(s, t);
      }
    }

    std::vector<std::uint32_t> face;
    std::vector<glm::dvec2> uvs;
    for (std::size_t f = 0; f < n_faces_; ++f) {
      Tokens tokens = next_content_line("face " + std::to_string(f));
      const auto size_token = *tokens.next();
      const auto size = parse_int(size_token);
      if (!size) fail_here("face size " + quote(size_token) + " is not an integer");
      if (*size < 3) {
        fail_here("face has " + std::to_string(*size) + " corner(s); a face needs at least 3");
      }
      if (static_cast<std::size_t>(*size) > tokens.remaining()) {
        fail_here("face promises " + std::to_string(*size) + " corners but lists fewer");
      }
      face.clear();
      uvs.clear();
      for (std::int64_t k = 0; k < *size; ++k) {
        const auto token = *tokens.next();
        const auto index = parse_int(token);
        if (!index) fail_here("vertex index " + quote(token) + " is not an integer");
        if (*index < 0 || static_cast<std::uint64_t>(*index) >= n_vertices_) {
          fail_here("face uses vertex " + std::to_string(*index) + " but the file has " +
                    std::to_string(n_vertices_) + " vertices (OFF counts from 0)");
        }
        face.push_back(static_cast<std::uint32_t>(*index));
        if (has_texcoords_) uvs.push_back(vertex_uvs[face.back()]);
      }
      mesh.add_face(face, uvs);
    }
    return mesh;
  }

 private:
  [[noreturn]] void fail_here(const std::string& why) const {
    fail(path_, "line " + std::to_string(lines_.line_number()) + ": " + why);
  }

  static bool has_content(std::string_view text) {
    LineReader lines(text);
    while (const auto line = lines.next()) {
      if (Tokens(line->substr(0, line->find('#'))).remaining() > 0) return true;
    }
    return false;
  }

  // The next line with content (comments stripped), or a "truncated" error naming `what`.
  Tokens next_content_line(const std::string& what) {
    while (const auto line = lines_.next()) {
      std::string_view content = *line;
      if (const auto hash = content.find('#'); hash != std::string_view::npos) {
        content = content.substr(0, hash);
      }
      Tokens tokens(content);
      if (tokens.remaining() > 0) return tokens;
    }
    fail(path_, "truncated: the file ends before " + what + " (the header promises " +
                    std::to_string(n_vertices_) + " vertices and " + std::to_string(n_faces_) +
                    " faces)");
  }

  double number(Tokens& tokens, const char* what) {
    const auto token = tokens.next();
    if (!token) fail_here(std::string("missing ") + what);
    const auto value = parse_double(*token);
    if (!value) fail_here(quote(*token) + " is not a number (" + what + ")");
    return *value;
  }

  void parse_keyword(std::string_view keyword) {
    std::string_view k = keyword;
    if (k.starts_with("ST")) {
      has_texcoords_ = true;
      k.remove_prefix(2);
    }
    if (k.starts_with("C")) k.remove_prefix(1);
    if (k.starts_with("N")) k.remove_prefix(1);
    if (k.starts_with("4") || k.starts_with("n")) {
      fail_here("'" + std::string(keyword) + "': only 3D OFF files are supported");
    }
    if (k != "OFF") {
      fail_here("not an OFF file: it starts with " + quote(keyword) +
                " instead of OFF (or COFF, NOFF, STOFF, ...)");
    }
  }

  // Counts may follow the keyword on its line or sit on the next content line.
  void read_counts(Tokens& header) {
    if (header.remaining() == 1) {
      const auto token = *header.next();
      if (token == "BINARY") fail_here("binary OFF is not supported; save it as ASCII OFF");
      fail_here("unexpected " + quote(token) + " after OFF");
    }
    Tokens counts = header.remaining() > 0 ? header : next_content_line("the vertex count");
    std::int64_t values[2] = {0, 0};
    const char* names[2] = {"vertex count", "face count"};
    for (int i = 0; i < 2; ++i) {
      const auto token = counts.next();
      if (!token) fail_here("the header needs 'vertices faces edges' counts");
      const auto value = parse_int(*token);
      if (!value || *value < 0) {
        fail_here(std::string(names[i]) + " " + quote(*token) + " is not a count >= 0");
      }
      values[i] = *value;
    }
    // Every vertex line takes at least 6 bytes ("0 0 0\n") and every face line 8: more than
    // the file can hold means a wrong header or a truncated file, and we refuse before
    // reserving memory for it.
    const auto bytes = static_cast<double>(text_.size());
    if (static_cast<double>(values[0]) * 6.0 + static_cast<double>(values[1]) * 8.0 > bytes) {
      fail_here("the header promises " + std::to_string(values[0]) + " vertices and " +
                std::to_string(values[1]) + " faces, more than a " + std::to_string(text_.size()) +
                "-byte file can hold (truncated or bad header)");
    }
    n_vertices_ = static_cast<std::size_t>(values[0]);
    n_faces_ = static_cast<std::size_t>(values[1]);
  }

  const std::filesystem::path& path_;
  std::string_view text_;
  LineReader lines_;
  bool has_texcoords_ = false;
  std::size_t n_vertices_ = 0;
  std::size_t n_faces_ = 0;
};

}  // namespace

RawMesh read_off(const std::filesystem::path& path) {
  const std::string text = read_file_bytes(path);
  if (text.find('\0') != std::string::npos) {
    fail(path, "contains binary data (NUL bytes); only ASCII OFF is supported");
  }
  RawMesh mesh = OffParser(path, text).parse();
  mesh.source = path.string();
  mesh.format = "off";
  return mesh;
}

}  // namespace texgen::surfaces::detail
