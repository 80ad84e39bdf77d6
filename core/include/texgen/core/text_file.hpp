#pragma once
/// \file
/// Whole-or-nothing text files (manifests, benchmark JSON, charts): written under a
/// temporary name beside the target and renamed over it only once everything was written.

#include <filesystem>
#include <string>

namespace texgen::core {

/// Checks, before any long work, that `path` can be written later: its folder exists and is
/// writable and `path` is not a folder. Throws core::Error naming the file and the reason.
void require_writable_destination(const std::filesystem::path& path);

/// Writes `text` to `path` atomically (the folder must exist). Throws core::Error naming the
/// file and the reason; on failure `path` is untouched and no temporary is left.
void write_text_file_atomically(const std::filesystem::path& path, const std::string& text);

namespace detail {
/// Writes `text` to `path` (a temporary name); errors name `reported_path`, the file the
/// user will see.
void write_text_file(const std::string& text, const std::filesystem::path& path,
                     const std::filesystem::path& reported_path);
}  // namespace detail

}  // namespace texgen::core
