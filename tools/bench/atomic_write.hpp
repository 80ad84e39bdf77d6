#pragma once
/// \file
/// Writes a whole file or nothing: the text goes to a temporary name beside the target,
/// which is renamed over the target only once everything was written.

#include <filesystem>
#include <string>

namespace texgen::bench {

/// Checks, before any long work, that `path` can be written later: its folder exists and is
/// writable and `path` is not a folder. Throws core::Error naming the file and the reason.
void require_writable_destination(const std::filesystem::path& path);

/// Writes `text` to `path` atomically. Throws core::Error naming the file and the reason.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace texgen::bench
