// Writeback: sync_file_range(SYNC_FILE_RANGE_WRITE) on a second descriptor of the file.

#include "writeback.hpp"

#include <fcntl.h>
#include <unistd.h>

namespace texgen::core::detail {

Writeback::Writeback(const std::filesystem::path& path)
    : fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC)) {}

Writeback::~Writeback() {
  if (fd_ >= 0) ::close(fd_);
}

void Writeback::start() const {
  if (fd_ >= 0) ::sync_file_range(fd_, 0, 0, SYNC_FILE_RANGE_WRITE);
}

}  // namespace texgen::core::detail
