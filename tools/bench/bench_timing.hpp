#pragma once
/// \file
/// Timing helpers for benchmarks: a sink the optimiser cannot see through, and the median
/// wall time of repeated runs (medians, because the machine is shared and noisy).

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <functional>
#include <vector>

namespace texgen::bench {

/// Makes `value` observable so the compiler cannot drop the work that produced it.
template <class T>
inline void do_not_optimize(const T& value) {
  __asm__ __volatile__("" : : "r,m"(value) : "memory");
}

/// Tells the compiler any memory may have been read or written (results stored in buffers
/// count as used).
inline void clobber_memory() {
  __asm__ __volatile__("" : : : "memory");
}

/// Median of `samples` (which it reorders); 0 for an empty vector.
inline double median(std::vector<double> samples) {
  if (samples.empty()) return 0.0;
  const std::size_t mid = samples.size() / 2;
  std::nth_element(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(mid),
                   samples.end());
  const double upper = samples[mid];
  if (samples.size() % 2 == 1) return upper;
  const double lower =
      *std::max_element(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lower + upper);
}

/// Runs `work` once untimed (warm-up: caches, page faults, dispatch), then `repeats` times
/// timed, and returns the median wall time in seconds. `repeats` >= 1.
inline double median_seconds(int repeats, const std::function<void()>& work) {
  using clock = std::chrono::steady_clock;
  work();
  clobber_memory();
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(repeats));
  for (int r = 0; r < repeats; ++r) {
    const auto start = clock::now();
    work();
    clobber_memory();
    times.push_back(std::chrono::duration<double>(clock::now() - start).count());
  }
  return median(std::move(times));
}

/// Runs every workload once untimed, then `repeats` rounds that each time every workload once
/// in turn, so drifts in the load of a shared machine hit all workloads alike and their
/// ratios stay meaningful. Returns each workload's median seconds, in order. `after_round`
/// (may be empty) runs after each round, e.g. to report progress.
inline std::vector<double> interleaved_median_seconds(
    int repeats, const std::vector<std::function<void()>>& workloads,
    const std::function<void()>& after_round = {}) {
  using clock = std::chrono::steady_clock;
  for (const auto& work : workloads) work();
  clobber_memory();
  std::vector<std::vector<double>> times(workloads.size());
  for (int r = 0; r < repeats; ++r) {
    for (std::size_t w = 0; w < workloads.size(); ++w) {
      const auto start = clock::now();
      workloads[w]();
      clobber_memory();
      times[w].push_back(std::chrono::duration<double>(clock::now() - start).count());
    }
    if (after_round) after_round();
  }
  std::vector<double> medians;
  for (auto& samples : times) medians.push_back(median(std::move(samples)));
  return medians;
}

}  // namespace texgen::bench
