// Atomic text files on top of StagedFiles (temporary name, then rename).

#include "texgen/core/text_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include "texgen/core/error.hpp"
#include "texgen/core/staged_files.hpp"

namespace texgen::core {

namespace detail {

void write_text_file(const std::string& text, const std::filesystem::path& path,
                     const std::filesystem::path& reported_path) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) {
    throw Error(reported_path.string(), std::string("cannot create: ") + std::strerror(errno));
  }
  const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
  const int write_errno = errno;
  if (std::fclose(file) != 0 || !written) {
    throw Error(reported_path.string(),
                std::string("cannot write: ") + std::strerror(written ? errno : write_errno));
  }
}

}  // namespace detail

void require_writable_destination(const std::filesystem::path& path) {
  const std::filesystem::path folder =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error)) {
    throw Error(path.string(), "folder '" + folder.string() + "' does not exist");
  }
  if (::access(folder.c_str(), W_OK) != 0) {
    throw Error(path.string(), "folder '" + folder.string() + "' is not writable");
  }
  if (std::filesystem::is_directory(path, error)) {
    throw Error(path.string(), "is a folder: give a file name");
  }
}

void write_text_file_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path folder =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  StagedFiles staged(folder);
  const std::string name = path.filename().string();
  detail::write_text_file(text, staged.stage(name), path);
  staged.commit();
}

}  // namespace texgen::core
