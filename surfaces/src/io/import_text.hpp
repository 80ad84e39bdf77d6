#pragma once
// Helpers shared by the text-format readers (OBJ, OFF): whole-file reading, line walking,
// tokenizing and strict number parsing, all failing with core::Error(path, "line N: ...").

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace texgen::surfaces::detail {

/// The whole file as bytes. Throws core::Error(path, ...) when it cannot be read or is
/// larger than this machine's memory (core::require_memory, before allocating).
std::string read_file_bytes(const std::filesystem::path& path);

/// [[noreturn]] core::Error(path, why).
[[noreturn]] void fail(const std::filesystem::path& path, const std::string& why);

/// Walks a text buffer line by line (LF or CRLF), numbering lines from 1.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : rest_(text) {}
  /// The next line without its terminator, or nothing at the end of the text.
  std::optional<std::string_view> next();
  std::size_t line_number() const { return line_; }

 private:
  std::string_view rest_;
  std::size_t line_ = 0;
};

/// Splits a line at spaces and tabs.
class Tokens {
 public:
  explicit Tokens(std::string_view line) : rest_(line) {}
  std::optional<std::string_view> next();
  /// Tokens not read yet, without consuming them.
  std::size_t remaining() const;

 private:
  std::string_view rest_;
};

/// The whole token as a double (accepts nan/inf: callers decide about them).
std::optional<double> parse_double(std::string_view token);
/// The whole token as a signed integer.
std::optional<std::int64_t> parse_int(std::string_view token);

/// `text` shortened to at most 40 characters, for quoting bad tokens in messages.
std::string quote(std::string_view text);

}  // namespace texgen::surfaces::detail
