#pragma once
/// \file
/// A group of files written under temporary names in their target folder and renamed into
/// place together, so that a failure leaves no partial group behind. Texture sets, textured
/// meshes (mesh + material + maps) and renders all land through it.

#include <filesystem>
#include <string>
#include <vector>

namespace texgen::core {

/// Not thread-safe: stage every file first, then write the temporaries in parallel if needed.
class StagedFiles {
 public:
  /// Files will land in `dir`, which must exist.
  explicit StagedFiles(std::filesystem::path dir);
  /// Removes every temporary (and, after a failed commit, every file already renamed).
  ~StagedFiles();
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;

  /// Reserves `file_name` (a plain name inside the folder) and returns the temporary path to
  /// write it to: `<dir>/.<file_name>.tmp-<pid>-<n>`.
  std::filesystem::path stage(const std::string& file_name);

  /// Final path of a staged file, for messages.
  std::filesystem::path final_path(const std::string& file_name) const { return dir_ / file_name; }

  /// Renames every temporary to its final name. Throws core::Error naming the file that
  /// could not be renamed; the files renamed before it are removed again.
  void commit();

 private:
  struct Entry {
    std::filesystem::path temporary;
    std::filesystem::path final;
    bool renamed = false;
  };
  std::filesystem::path dir_;
  std::vector<Entry> entries_;
  bool committed_ = false;
};

}  // namespace texgen::core
