#pragma once
/// \file
/// The output folder of a command: created up front (so a bad path fails before long work)
/// and removed again if the command fails before anything was written into it.

#include <filesystem>
#include <vector>

namespace texgen::cli {

class OutputFolder {
 public:
  /// Creates `dir` and any missing parents and checks that files can be created in it, then
  /// cleans up after killed runs (core::recover_output_folder). Throws core::Error naming the
  /// folder and the reason.
  explicit OutputFolder(const std::filesystem::path& dir);
  /// Unless keep() was called, removes the folders this object created, if still empty.
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// The command succeeded: leave the folders in place.
  void keep() { created_.clear(); }

 private:
  std::vector<std::filesystem::path> created_;  ///< deepest first
};

}  // namespace texgen::cli
