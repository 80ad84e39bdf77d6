// Progress on stderr: `label: NN%`, carriage-return updated, only on a terminal.

#include "texgen/core/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace texgen::core {

namespace {
constexpr auto kPrintInterval = std::chrono::milliseconds(100);
}  // namespace

Progress::Progress(std::string label, std::size_t total, bool enabled)
    : label_(std::move(label)),
      total_(std::max<std::size_t>(total, 1)),
      enabled_(enabled && isatty(fileno(stderr)) != 0),
      last_print_(std::chrono::steady_clock::now()) {}

Progress::~Progress() {
  if (enabled_) {
    print(true);
  }
}

void Progress::advance(std::size_t units) {
  done_.fetch_add(units, std::memory_order_relaxed);
  if (!enabled_) {
    return;
  }
  // Workers never wait for the printer: whoever holds the lock prints, the others go on.
  std::unique_lock lock(print_mutex_, std::try_to_lock);
  if (!lock.owns_lock()) {
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (now - last_print_ < kPrintInterval) {
    return;
  }
  last_print_ = now;
  lock.unlock();
  print(false);
}

Progress& Progress::silent() {
  static Progress silent_progress("", 1, false);
  return silent_progress;
}

void Progress::print(bool final) {
  const std::lock_guard lock(print_mutex_);
  const std::size_t done = std::min(done_.load(std::memory_order_relaxed), total_);
  const auto percent = static_cast<unsigned>((done * 100) / total_);
  std::fprintf(stderr, "\r%s: %3u%%%s", label_.c_str(), percent, final ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace texgen::core
