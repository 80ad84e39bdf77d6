// The memory check for declared sizes: machine memory from sysconf, one message format.

#include "texgen/core/memory_budget.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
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

std::uint64_t parse_memory_size(const std::string& text) {
  const auto refuse = [&text] {
    return Error("--max-memory " + text,
                 "must be a size such as 2G, 512M or 800000000 (bytes; K, M, G, T are powers of "
                 "1024), at least 1M");
  };
  std::size_t end = 0;
  long double number = 0.0L;
  try {
    number = std::stold(text, &end);
  } catch (const std::exception&) {
    throw refuse();
  }
  if (text.empty() || !std::isdigit(static_cast<unsigned char>(text.front()))) throw refuse();
  std::string unit = text.substr(end);
  for (char& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  long double scale = 1.0L;
  const std::string prefixes = "KMGT";
  if (!unit.empty() && prefixes.find(unit.front()) != std::string::npos) {
    for (std::size_t i = 0; i <= prefixes.find(unit.front()); ++i) scale *= 1024.0L;
    unit.erase(0, 1);
    if (unit == "IB" || unit == "B") unit.clear();
  } else if (unit == "B") {
    unit.clear();
  }
  const long double bytes = number * scale;
  if (!unit.empty() || !std::isfinite(bytes) || bytes < 1024.0L * 1024.0L || bytes > 1e19L) {
    throw refuse();
  }
  return static_cast<std::uint64_t>(bytes);
}

void require_within_memory_limit(const std::string& job, long double bytes, std::uint64_t limit,
                                 const std::string& hint) {
  if (limit == 0 || bytes <= static_cast<long double>(limit)) return;
  throw Error(job, "would need about " + memory_text(bytes) + ", over --max-memory " +
                       memory_text(static_cast<long double>(limit)) + "; " + hint);
}

long double texture_set_peak_bytes(long double width, long double height) {
  // Float maps: colour 3, height 1, normal 3 channels; encoded while writing: 8-bit colour
  // and normal, 16-bit height; 2 bytes a pixel for the encoders' and zlib's buffers.
  constexpr long double kBytesPerPixel = (3 + 1 + 3) * 4 + 3 + 2 + 3 + 2;
  return kProgramBaseBytes + kBytesPerPixel * width * height;
}

}  // namespace texgen::core

namespace texgen::core {

long double streamed_texture_set_peak_bytes(long double width, long double height, int threads) {
  // Float maps 28 bytes a texel; encoded rows 3; per PNG map its filtered rows, deflated
  // bytes and chunk (3 + 2 + 3 bytes a texel, three times over): 55, rounded up to 56.
  constexpr long double kBandBytesPerTexel = 56.0L;
  const long double rows = std::min(height, std::max(8.0L, std::floor(65536.0L / width)));
  const long double bands_in_flight = 2.0L * static_cast<long double>(std::max(threads, 1)) + 2.0L;
  return kProgramBaseBytes + bands_in_flight * rows * width * kBandBytesPerTexel;
}

}  // namespace texgen::core
