// The memory check for declared sizes: machine memory from sysconf, one message format.

#include "texgen/core/memory_budget.hpp"

#include <unistd.h>

#include <array>
#include <cstdio>

#include "texgen/core/error.hpp"

namespace texgen::core {

std::uint64_t machine_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0) return 0;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size);
}

std::string memory_text(long double bytes) {
  constexpr std::array<const char*, 7> units{"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  std::size_t unit = 0;
  while (bytes >= 1024.0L && unit + 1 < units.size()) {
    bytes /= 1024.0L;
    ++unit;
  }
  std::array<char, 48> text{};
  if (unit == 0) {
    std::snprintf(text.data(), text.size(), "%.0Lf %s", bytes, units[unit]);
  } else {
    std::snprintf(text.data(), text.size(), "%.1Lf %s", bytes, units[unit]);
  }
  return text.data();
}

void require_memory(const std::string& subject, const std::string& what, long double bytes) {
  const std::uint64_t available = machine_memory_bytes();
  if (available == 0 || bytes <= static_cast<long double>(available)) return;
  throw Error(subject, what + ", which would need " + memory_text(bytes) +
                           " of memory, but this machine has " +
                           memory_text(static_cast<long double>(available)));
}

void require_image_memory(const std::string& subject, int width, int height, int depth,
                          int channels) {
  if (width <= 0 || height <= 0 || channels <= 0) return;
  const int layers = depth > 1 ? depth : 1;
  const long double bytes = static_cast<long double>(width) * static_cast<long double>(height) *
                            static_cast<long double>(layers) * static_cast<long double>(channels) *
                            4.0L;
  std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (layers > 1) size += "x" + std::to_string(layers);
  require_memory(subject,
                 "its header declares " + size + " pixels of " + std::to_string(channels) +
                     " channel" + (channels == 1 ? "" : "s"),
                 bytes);
}

}  // namespace texgen::core
