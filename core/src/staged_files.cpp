// The stage / commit / roll-forward protocol of StagedFiles, and the recovery of folders that
// killed runs left behind.

#include "texgen/core/staged_files.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <system_error>

#include "texgen/core/error.hpp"

namespace texgen::core {

namespace fs = std::filesystem;

namespace {

/// Distinguishes the stage folders of concurrent writers inside one process.
std::atomic<unsigned> staged_counter{0};

const char* subfolder(StagedRole role) {
  return role == StagedRole::marker ? "markers" : "parts";
}

/// fsync of a file or folder; returns errno, 0 on success.
int flush_to_disk(const fs::path& path, bool folder) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | (folder ? O_DIRECTORY : 0));
  if (fd < 0) return errno;
  const int result = ::fsync(fd) == 0 ? 0 : errno;
  ::close(fd);
  return result;
}

/// Names (plain files) inside `folder`, in directory order; empty when it does not exist.
std::vector<std::string> names_in(const fs::path& folder) {
  std::vector<std::string> names;
  std::error_code error;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    names.push_back(it->path().filename().string());
  }
  return names;
}

/// Step 3 of the protocol: old markers out, parts in, new markers in, journal gone. Safe to
/// repeat after a kill at any point of it. Throws core::Error on a failed rename.
void roll_forward(const fs::path& dir, const fs::path& journal) {
  const fs::path markers = journal / subfolder(StagedRole::marker);
  const std::vector<std::string> marker_names = names_in(markers);
  for (const std::string& name : marker_names) {
    std::error_code ignored;
    fs::remove(dir / name, ignored);  // a reader must never see an old manifest over new maps
  }
  for (const char* folder : {"parts", "markers"}) {
    for (const std::string& name : names_in(journal / folder)) {
      std::error_code error;
      fs::rename(journal / folder / name, dir / name, error);
      if (error) {
        throw Error((dir / name).string(),
                    "cannot rename the written file into place: " + error.message() +
                        "; the next texgen run into this folder finishes the commit");
      }
    }
  }
  flush_to_disk(dir, true);
  std::error_code ignored;
  fs::remove_all(journal, ignored);
}

/// The pid in ".texgen-stage-<pid>-<n>" after `prefix`, or 0 when the name is not of that form.
pid_t pid_in_name(const std::string& name, const std::string& prefix) {
  if (name.rfind(prefix, 0) != 0) return 0;
  const std::string rest = name.substr(prefix.size());
  const std::size_t dash = rest.find('-');
  if (dash == 0 || dash == std::string::npos || dash + 1 == rest.size()) return 0;
  if (rest.find_first_not_of("0123456789-") != std::string::npos ||
      rest.find('-', dash + 1) != std::string::npos || dash > 9) {
    return 0;
  }
  return static_cast<pid_t>(std::stol(rest.substr(0, dash)));
}

bool process_alive(pid_t pid) {
  return pid == ::getpid() || ::kill(pid, 0) == 0 || errno == EPERM;
}

}  // namespace

void recover_output_folder(const fs::path& dir) {
  std::error_code error;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    const bool commit = name.rfind(kCommitPrefix, 0) == 0;
    const pid_t pid = pid_in_name(name, commit ? kCommitPrefix : kStagePrefix);
    std::error_code status_error;
    if (pid <= 0 || !fs::is_directory(it->symlink_status(status_error)) || process_alive(pid)) {
      continue;
    }
    // The lock too: a process of another pid namespace sharing the folder may still be alive.
    const int fd = ::open(it->path().c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      try {
        if (commit) {
          roll_forward(dir, it->path());
        } else {
          std::error_code ignored;
          fs::remove_all(it->path(), ignored);
        }
      } catch (const Error&) {
        // Left for a later run; this run's own writes report their own failures.
      }
    }
    ::close(fd);
  }
}

StagedFiles::StagedFiles(fs::path dir) : dir_(std::move(dir)) {}

StagedFiles::~StagedFiles() {
  const bool past_commit_point = stage_dir_.filename().string().rfind(kCommitPrefix, 0) == 0;
  if (!committed_ && !stage_dir_.empty() && !past_commit_point) {
    std::error_code ignored;
    fs::remove_all(stage_dir_, ignored);
  }
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

fs::path StagedFiles::stage(const std::string& file_name, StagedRole role) {
  if (file_name.empty() || file_name == "." || file_name == ".." ||
      file_name.find_first_of(std::string("/\0", 2)) != std::string::npos) {
    throw Error(final_path(file_name).string(), "must be a plain file name inside the folder");
  }
  for (const Entry& entry : entries_) {
    if (entry.name == file_name) {
      throw Error(final_path(file_name).string(), "is written twice by one command");
    }
  }
  if (stage_dir_.empty()) {
    recover_output_folder(dir_);
    fs::path folder;
    for (;;) {
      folder = dir_ / (kStagePrefix + std::to_string(::getpid()) + "-" +
                       std::to_string(staged_counter.fetch_add(1)));
      if (::mkdir(folder.c_str(), 0777) == 0) break;
      if (errno != EEXIST) {
        throw Error(final_path(file_name).string(),
                    std::string("cannot create the stage folder: ") + std::strerror(errno));
      }
    }
    stage_dir_ = folder;
    lock_fd_ = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (lock_fd_ >= 0) ::flock(lock_fd_, LOCK_EX);
    for (const StagedRole kind : {StagedRole::part, StagedRole::marker}) {
      if (::mkdir((folder / subfolder(kind)).c_str(), 0777) != 0) {
        throw Error(final_path(file_name).string(),
                    std::string("cannot create the stage folder: ") + std::strerror(errno));
      }
    }
  }
  entries_.push_back({file_name, role});
  return stage_dir_ / subfolder(role) / file_name;
}

void StagedFiles::commit() {
  if (stage_dir_.empty()) {
    committed_ = true;
    return;
  }
  // Before the commit point: anything wrong leaves the visible folder as it was.
  for (const Entry& entry : entries_) {
    std::error_code error;
    if (fs::is_directory(final_path(entry.name), error)) {
      throw Error(final_path(entry.name).string(), "a folder is in the way of the file to write");
    }
    const int flushed = flush_to_disk(stage_dir_ / subfolder(entry.role) / entry.name, false);
    if (flushed != 0) {
      throw Error(final_path(entry.name).string(),
                  std::string("cannot flush the written file to disk: ") + std::strerror(flushed));
    }
  }
  for (const fs::path& folder : {stage_dir_ / subfolder(StagedRole::part),
                                 stage_dir_ / subfolder(StagedRole::marker), stage_dir_}) {
    if (const int flushed = flush_to_disk(folder, true); flushed != 0) {
      throw Error(dir_.string(),
                  std::string("cannot flush the stage folder to disk: ") + std::strerror(flushed));
    }
  }
  std::string journal_name = stage_dir_.filename().string();
  journal_name.replace(0, std::strlen(kStagePrefix), kCommitPrefix);
  const fs::path journal = dir_ / journal_name;
  std::error_code error;
  fs::rename(stage_dir_, journal, error);
  if (error) {
    throw Error(dir_.string(), "cannot commit the written files: " + error.message());
  }
  stage_dir_ = journal;  // the commit point: from here on the files land, now or next run
  flush_to_disk(dir_, true);
  roll_forward(dir_, journal);
  committed_ = true;
}

}  // namespace texgen::core
