// stays_inside_folder: a lexical check, the same for every reader that follows file names.

#include "texgen/core/contained_path.hpp"

#include <filesystem>

namespace texgen::core {

bool stays_inside_folder(std::string_view relative) {
  if (relative.empty()) return false;
  const std::filesystem::path path(relative);
  if (path.is_absolute() || path.has_root_name() || path.has_root_directory()) return false;
  const std::filesystem::path normal = path.lexically_normal();
  if (normal.empty() || normal == ".") return false;
  return *normal.begin() != "..";
}

}  // namespace texgen::core
