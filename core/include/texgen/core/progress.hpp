#pragma once
/// \file
/// Progress on long work, printed to stderr only when it is a terminal and not silenced.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace texgen::core {

/// Thread-safe progress counter. Prints `label: NN%` lines (carriage-return updated) to
/// stderr at most every 100 ms, only if `enabled` and stderr is a terminal.
class Progress {
 public:
  /// `total` units of work (> 0); `enabled` false silences it (e.g. `--quiet`).
  Progress(std::string label, std::size_t total, bool enabled);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Records `units` more units done. Cheap when disabled.
  void advance(std::size_t units);

  /// Units recorded so far (may exceed the total).
  std::size_t done() const noexcept { return done_.load(std::memory_order_relaxed); }

  /// A progress object that never prints.
  static Progress& silent();

 private:
  void print(bool final);

  std::string label_;
  std::size_t total_;
  bool enabled_;
  std::atomic<std::size_t> done_{0};
  std::mutex print_mutex_;
  std::chrono::steady_clock::time_point last_print_;
};

}  // namespace texgen::core
