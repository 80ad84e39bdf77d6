#include "io/gltf_uris.hpp"

#include <cctype>
#include <cstdint>
#include <string>

#include <tiny_gltf.h>
#include <nlohmann/json.hpp>

#include "io/import_text.hpp"
#include "texgen/core/contained_path.hpp"

namespace texgen::surfaces::detail {

namespace {

std::uint32_t little_endian_u32(std::string_view bytes, std::size_t offset) {
  std::uint32_t value = 0;
  for (std::size_t i = 4; i-- > 0;) {
    value = (value << 8) | static_cast<unsigned char>(bytes[offset + i]);
  }
  return value;
}

}  // namespace

std::string_view gltf_json_text(std::string_view bytes, bool binary) {
  if (!binary) return bytes;
  constexpr std::size_t kHeader = 12;
  constexpr std::size_t kChunkHeader = 8;
  constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
  if (bytes.size() < kHeader + kChunkHeader || !bytes.starts_with("glTF")) return {};
  const std::size_t length = little_endian_u32(bytes, kHeader);
  if (little_endian_u32(bytes, kHeader + 4) != kJsonChunk) return {};
  if (length > bytes.size() - kHeader - kChunkHeader) return {};
  return bytes.substr(kHeader + kChunkHeader, length);
}

namespace {

// RFC 3986: ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) ":".
bool has_scheme(std::string_view uri) {
  const auto colon = uri.find(':');
  if (colon == std::string_view::npos || colon == 0) return false;
  if (!std::isalpha(static_cast<unsigned char>(uri[0]))) return false;
  for (const char c : uri.substr(0, colon)) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '+' && c != '-' && c != '.') {
      return false;
    }
  }
  return true;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// The file name tinygltf would open: %XX decoded, '+' as a space (as its urldecode does).
std::string percent_decoded(std::string_view uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '+') {
      out += ' ';
    } else if (uri[i] == '%' && i + 2 < uri.size() && hex_digit(uri[i + 1]) >= 0 &&
               hex_digit(uri[i + 2]) >= 0) {
      out += static_cast<char>(hex_digit(uri[i + 1]) * 16 + hex_digit(uri[i + 2]));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

void check_uri(const std::filesystem::path& path, const std::string& uri,
               const std::string& owner) {
  if (uri.empty()) return;  // a .glb's own binary chunk
  const std::string named = owner + " uri " + quote(uri);
  if (uri.starts_with("data:")) {
    if (tinygltf::IsDataURI(uri)) return;
    fail(path, named + " is not a base64 data: uri (data:<type>;base64,...)");
  }
  if (has_scheme(uri)) {
    fail(path, named + " uses the '" + uri.substr(0, uri.find(':') + 1) +
                   "' scheme; only data: uris and files beside the glTF are read");
  }
  const std::string file = percent_decoded(uri);
  if (file.starts_with("/") || file.starts_with("\\")) {
    fail(path, named + " is an absolute path; only files beside the glTF are read");
  }
  if (!core::stays_inside_folder(file)) {
    fail(path, named + " leads outside the glTF file's folder; only files beside it are read");
  }
}

void check_uris_of(const std::filesystem::path& path, const nlohmann::json& gltf, const char* array,
                   const char* owner) {
  if (!gltf.contains(array) || !gltf[array].is_array()) return;
  const nlohmann::json& entries = gltf[array];
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const nlohmann::json& entry = entries[i];
    if (entry.is_object() && entry.contains("uri") && entry["uri"].is_string()) {
      check_uri(path, entry["uri"].get<std::string>(), owner + (" " + std::to_string(i)));
    }
  }
}

}  // namespace

void check_gltf_uris(const std::filesystem::path& path, std::string_view bytes, bool binary) {
  const std::string_view text = gltf_json_text(bytes, binary);
  const nlohmann::json gltf = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
  if (gltf.is_discarded() || !gltf.is_object()) return;
  check_uris_of(path, gltf, "buffers", "buffer");
  check_uris_of(path, gltf, "images", "image");
}

}  // namespace texgen::surfaces::detail
