// Temporary names, then renames: the atomic part of writing a texture set.

#include "texgen/core/staged_files.hpp"

#include <unistd.h>

#include <atomic>
#include <system_error>

#include "texgen/core/error.hpp"

namespace texgen::core {

namespace {
/// Distinguishes temporaries of concurrent writers inside one process.
std::atomic<unsigned> staged_counter{0};
}  // namespace

StagedFiles::StagedFiles(std::filesystem::path dir) : dir_(std::move(dir)) {}

StagedFiles::~StagedFiles() {
  if (committed_) {
    return;
  }
  for (const Entry& entry : entries_) {
    std::error_code ignored;
    std::filesystem::remove(entry.renamed ? entry.final : entry.temporary, ignored);
  }
}

std::filesystem::path StagedFiles::stage(const std::string& file_name) {
  const std::string temporary_name = "." + file_name + ".tmp-" + std::to_string(getpid()) + "-" +
                                     std::to_string(staged_counter.fetch_add(1));
  entries_.push_back({dir_ / temporary_name, dir_ / file_name, false});
  return entries_.back().temporary;
}

void StagedFiles::commit() {
  // A folder in the way is the one likely rename failure: find it before touching anything.
  for (const Entry& entry : entries_) {
    std::error_code error;
    if (std::filesystem::is_directory(entry.final, error)) {
      throw Error(entry.final.string(), "a folder is in the way of the file to write");
    }
  }
  for (Entry& entry : entries_) {
    std::error_code error;
    std::filesystem::rename(entry.temporary, entry.final, error);
    if (error) {
      throw Error(entry.final.string(),
                  "cannot rename the written file into place: " + error.message());
    }
    entry.renamed = true;
  }
  committed_ = true;
}

}  // namespace texgen::core
