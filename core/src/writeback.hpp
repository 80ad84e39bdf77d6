#pragma once
// Starts the kernel writing a file's cached pages to disk while the file is still being
// written, so the fsync of the commit (StagedFiles::commit) waits for little. A hint only:
// durability still comes from that fsync.

#include <filesystem>

namespace texgen::core::detail {

class Writeback {
 public:
  /// Opens `path` (already created) for the hints; does nothing if it cannot.
  explicit Writeback(const std::filesystem::path& path);
  ~Writeback();
  Writeback(const Writeback&) = delete;
  Writeback& operator=(const Writeback&) = delete;

  /// Asks for asynchronous writeback of everything written so far (sync_file_range).
  void start() const;

 private:
  int fd_ = -1;
};

}  // namespace texgen::core::detail
