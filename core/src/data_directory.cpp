// data_directory: $TEXGEN_DATA_DIR, else the nearest `share/texgen` above the executable.

#include "texgen/core/data_directory.hpp"

#include <cstdlib>
#include <string>
#include <system_error>

#include "texgen/core/error.hpp"

namespace texgen::core {

namespace {

std::filesystem::path running_executable() {
  std::error_code error;
  std::filesystem::path path = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) {
    throw Error("texgen's data folder",
                "cannot locate the running executable (/proc/self/exe: " + error.message() +
                    "); set " + kDataDirectoryVariable + " to the folder holding presets/");
  }
  return path;
}

}  // namespace

std::filesystem::path data_directory() {
  if (const char* variable = std::getenv(kDataDirectoryVariable);
      variable != nullptr && *variable != '\0') {
    std::filesystem::path folder(variable);
    std::error_code error;
    if (!std::filesystem::is_directory(folder, error)) {
      throw Error(std::string(kDataDirectoryVariable) + "=" + folder.string(),
                  "is not a folder; point it at texgen's data folder (the one holding "
                  "presets/), or unset it");
    }
    return folder;
  }
  const std::filesystem::path executable = running_executable();
  for (std::filesystem::path folder = executable.parent_path(); !folder.empty();
       folder = folder.parent_path()) {
    const std::filesystem::path candidate = folder / "share" / "texgen";
    std::error_code error;
    if (std::filesystem::is_directory(candidate, error)) return candidate;
    if (folder == folder.root_path()) break;
  }
  throw Error("texgen's data folder", "no share/texgen beside or above " + executable.string() +
                                          " (install with `cmake --install`, or set " +
                                          kDataDirectoryVariable +
                                          " to the folder holding presets/)");
}

std::filesystem::path data_directory(const std::filesystem::path& relative) {
  return data_directory() / relative;
}

}  // namespace texgen::core
