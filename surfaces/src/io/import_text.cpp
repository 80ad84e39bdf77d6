#include "io/import_text.hpp"

#include <charconv>
#include <cstdlib>
#include <fstream>
#include <system_error>

#include "texgen/core/error.hpp"
#include "texgen/core/memory_budget.hpp"

namespace texgen::surfaces::detail {

std::string read_file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open the file for reading");
  std::string bytes;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) fail(path, "cannot determine the file size");
  core::require_memory(path.string(), "the file is " + std::to_string(size) + " bytes",
                       static_cast<long double>(size));
  bytes.resize(static_cast<std::size_t>(size));
  in.seekg(0, std::ios::beg);
  in.read(bytes.data(), size);
  if (!in) fail(path, "read error");
  return bytes;
}

void fail(const std::filesystem::path& path, const std::string& why) {
  throw core::Error(path.string(), why);
}

std::optional<std::string_view> LineReader::next() {
  if (rest_.empty()) return std::nullopt;
  const std::size_t end = rest_.find('\n');
  std::string_view line = rest_.substr(0, end);
  rest_ = end == std::string_view::npos ? std::string_view{} : rest_.substr(end + 1);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  ++line_;
  return line;
}

namespace {
bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}
}  // namespace

std::optional<std::string_view> Tokens::next() {
  std::size_t i = 0;
  while (i < rest_.size() && is_blank(rest_[i])) ++i;
  if (i == rest_.size()) {
    rest_ = {};
    return std::nullopt;
  }
  std::size_t j = i;
  while (j < rest_.size() && !is_blank(rest_[j])) ++j;
  std::string_view token = rest_.substr(i, j - i);
  rest_ = rest_.substr(j);
  return token;
}

std::size_t Tokens::remaining() const {
  Tokens copy = *this;
  std::size_t n = 0;
  while (copy.next()) ++n;
  return n;
}

std::optional<double> parse_double(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc{} || end != token.data() + token.size() || token.empty()) {
    // Out of range (1e999, 1e-999): strtod gives +-HUGE_VAL or the underflowed value.
    if (ec == std::errc::result_out_of_range && end == token.data() + token.size()) {
      const std::string copy(token);
      return std::strtod(copy.c_str(), nullptr);
    }
    return std::nullopt;
  }
  return value;
}

std::optional<std::int64_t> parse_int(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc{} || end != token.data() + token.size() || token.empty()) {
    return std::nullopt;
  }
  return value;
}

std::string quote(std::string_view text) {
  constexpr std::size_t kMax = 40;
  std::string out = "'";
  for (char c : text.substr(0, kMax)) {
    const auto u = static_cast<unsigned char>(c);
    out += (u < 0x20 || u >= 0x7f) ? '?' : c;
  }
  if (text.size() > kMax) out += "...";
  return out + "'";
}

}  // namespace texgen::surfaces::detail
