// Output folders that vanish again when a command fails before writing.

#include "output_folder.hpp"

#include <system_error>

#include "texgen/core/staged_files.hpp"
#include "texgen/core/texture_set.hpp"

namespace texgen::cli {

OutputFolder::OutputFolder(const std::filesystem::path& dir) {
  std::error_code error;
  std::filesystem::path missing = std::filesystem::absolute(dir, error).lexically_normal();
  while (!error && !missing.empty() && !std::filesystem::exists(missing, error)) {
    created_.push_back(missing);
    if (missing == missing.parent_path()) {
      break;
    }
    missing = missing.parent_path();
  }
  try {
    core::prepare_output_folder(dir);
  } catch (...) {
    created_.clear();  // nothing of ours to remove: the folder could not be made
    throw;
  }
  core::recover_output_folder(dir);  // what killed runs left, before this run adds to it
}

OutputFolder::~OutputFolder() {
  for (const std::filesystem::path& folder : created_) {
    std::error_code ignored;
    // remove() deletes a folder only if it is empty, so nothing anyone wrote is lost.
    if (!std::filesystem::remove(folder, ignored)) {
      break;
    }
  }
}

}  // namespace texgen::cli
