#pragma once
/// \file
/// A group of files that lands in its folder as a whole or not at all, even when the process
/// is killed at any moment. Texture sets, textured meshes (mesh + material + maps), renders,
/// turntables and reports all land through it. The protocol (docs/reliability.md):
///  1. staging: every file is written into a hidden folder `<dir>/.texgen-stage-<pid>-<n>/`
///     (`parts/` and `markers/`), each flushed to disk (fsync); the visible folder is untouched;
///  2. commit point: that folder is renamed to `.texgen-commit-<pid>-<n>` (one atomic rename);
///  3. roll forward: the old markers (manifests: the files a group is opened through) are
///     removed, the parts renamed into place, then the new markers, and the journal removed.
/// A run killed in 1 leaves a stage folder, which the next writer into `dir` deletes; killed
/// in 3 leaves a commit folder, which the next writer into `dir` finishes (step 3 again).

#include <filesystem>
#include <string>
#include <vector>

namespace texgen::core {

/// How a staged file takes part in the commit.
enum class StagedRole {
  part,   ///< renamed into place first (maps, meshes, materials, frames)
  marker  ///< the group's entry point (a manifest): removed first, renamed into place last
};

/// Not thread-safe: stage every file first, then write the temporaries in parallel if needed.
class StagedFiles {
 public:
  /// Files will land in `dir`, which must exist when the first file is staged.
  explicit StagedFiles(std::filesystem::path dir);
  /// Unless committed, removes the stage folder and everything in it.
  ~StagedFiles();
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;

  /// Reserves `file_name` (a plain name inside the folder, staged once) and returns the
  /// temporary path to write it to, inside the hidden stage folder. The first call recovers
  /// what killed runs left in the folder (recover_output_folder) and creates the stage folder.
  /// Throws core::Error when the name is not plain or the stage folder cannot be created.
  std::filesystem::path stage(const std::string& file_name, StagedRole role = StagedRole::part);

  /// Final path of a staged file, for messages.
  std::filesystem::path final_path(const std::string& file_name) const { return dir_ / file_name; }

  /// Flushes every staged file, passes the commit point and renames them into place. Throws
  /// core::Error naming the file and the reason; before the commit point nothing visible has
  /// changed and the stage folder is removed again.
  void commit();

 private:
  struct Entry {
    std::string name;
    StagedRole role = StagedRole::part;
  };
  std::filesystem::path dir_;
  std::filesystem::path stage_dir_;  ///< empty until the first stage()
  int lock_fd_ = -1;                 ///< flock on stage_dir_: tells live runs from dead ones
  std::vector<Entry> entries_;
  bool committed_ = false;
};

/// Prefix of the hidden folders a run stages into (`.texgen-stage-<pid>-<n>`) and commits
/// from (`.texgen-commit-<pid>-<n>`).
inline constexpr const char* kStagePrefix = ".texgen-stage-";
inline constexpr const char* kCommitPrefix = ".texgen-commit-";

/// Cleans `dir` after killed runs: deletes each stage folder and finishes each commit folder
/// whose run is gone (its process is dead and its lock free), leaving live runs' folders and
/// everything else alone. Does nothing when `dir` does not exist. Best effort: never throws.
void recover_output_folder(const std::filesystem::path& dir);

}  // namespace texgen::core
