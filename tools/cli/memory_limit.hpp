#pragma once
/// \file
/// --max-memory: each command estimates its peak from its sizes before allocating and is
/// refused, with nothing written, when the estimate exceeds the limit.

#include <functional>
#include <string>

#include "global_options.hpp"

namespace texgen::cli {

/// Throws core::Error("<job> (would need about X, over --max-memory Y; use --size N or raise
/// --max-memory)") when --max-memory is set and `bytes(size)` exceeds it. `size_flag` names
/// the flag the hint suggests ("--size"); the hint names the largest power of two up to `size`
/// whose estimate fits, or only "raise --max-memory" when none does.
void require_memory_limit(const GlobalOptions& global, const std::string& job, int size,
                          const std::string& size_flag,
                          const std::function<long double(int size)>& bytes);

}  // namespace texgen::cli
