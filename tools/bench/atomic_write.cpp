#include "atomic_write.hpp"

#include <cstdio>
#include <fstream>
#include <system_error>

#include <unistd.h>

#include "texgen/core/error.hpp"

namespace texgen::bench {

void require_writable_destination(const std::filesystem::path& path) {
  const std::filesystem::path folder =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error)) {
    throw core::Error(path.string(), "folder '" + folder.string() + "' does not exist");
  }
  if (::access(folder.c_str(), W_OK) != 0) {
    throw core::Error(path.string(), "folder '" + folder.string() + "' is not writable");
  }
  if (std::filesystem::is_directory(path, error)) {
    throw core::Error(path.string(), "is a folder: give a file name");
  }
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::path temp = path;
  temp += ".tmp" + std::to_string(::getpid());
  {
    std::ofstream file(temp, std::ios::binary | std::ios::trunc);
    if (!file) {
      throw core::Error(path.string(),
                        "cannot create it: check that the folder exists and is writable");
    }
    file << text;
    file.flush();
    if (!file) {
      std::error_code ignored;
      std::filesystem::remove(temp, ignored);
      throw core::Error(path.string(), "write failed (disk full?)");
    }
  }
  std::error_code error;
  std::filesystem::rename(temp, path, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw core::Error(path.string(), "cannot replace it: " + error.message());
  }
}

}  // namespace texgen::bench
