#pragma once
// One segment of a raw deflate stream (RFC 1951): segments compressed independently (in
// parallel) and concatenated in order form one valid stream, because every segment but the
// last ends byte-aligned with an empty stored block (a sync flush) and the last ends the
// stream. The speed / size trade-off is the level's.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace texgen::core::detail {

/// Lowest and highest deflate levels: 0 stores (no compression), 1-3 use ISA-L's igzip
/// (fast), 4-9 zlib (smaller, slower).
inline constexpr int kMinDeflateLevel = 0;
inline constexpr int kMaxDeflateLevel = 9;

/// Compresses `size` bytes at `level` (kMinDeflateLevel..kMaxDeflateLevel) as a segment
/// into `out` from byte `offset` on, growing `out` when needed (never shrinking it, so a
/// reused buffer is not cleared again), and returns the end of the segment in `out`.
/// `last` ends the stream. Throws core::Error when the compressor fails.
std::size_t deflate_segment(const std::uint8_t* data, std::size_t size, int level, bool last,
                            std::vector<std::uint8_t>& out, std::size_t offset);

}  // namespace texgen::core::detail
