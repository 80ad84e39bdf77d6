#include "memory_limit.hpp"

#include <cstdint>

#include "texgen/core/memory_budget.hpp"

namespace texgen::cli {

void require_memory_limit(const GlobalOptions& global, const std::string& job, int size,
                          const std::string& size_flag,
                          const std::function<long double(int size)>& bytes) {
  if (global.max_memory_text.empty()) return;
  const std::uint64_t limit = core::parse_memory_size(global.max_memory_text);
  const long double needed = bytes(size);
  if (needed <= static_cast<long double>(limit)) return;
  int fitting = 1;
  while (fitting * 2 < size) fitting *= 2;
  while (fitting >= 1 && bytes(fitting) > static_cast<long double>(limit)) fitting /= 2;
  const std::string hint =
      fitting >= 1 ? "use " + size_flag + " " + std::to_string(fitting) + " or raise --max-memory"
                   : std::string("raise --max-memory");
  core::require_within_memory_limit(job, needed, limit, hint);
}

}  // namespace texgen::cli
