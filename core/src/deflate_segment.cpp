// deflate_segment: ISA-L igzip for the fast levels, zlib for level 0 and the slow levels.

#include "deflate_segment.hpp"

#include <isa-l/igzip_lib.h>
#include <zlib.h>

#include <string>

#include "texgen/core/error.hpp"

namespace texgen::core::detail {

namespace {

/// Room for any segment of `size` bytes: stored blocks cost 5 bytes per 16 KiB at worst.
std::size_t segment_bound(std::size_t size) {
  return size + size / 1024 * 5 / 16 + 5 * (size / 16384 + 2) + 64;
}

/// Grows `out` to at least `size` bytes.
void reserve_bytes(std::vector<std::uint8_t>& out, std::size_t size) {
  if (out.size() < size) out.resize(size);
}

std::size_t deflate_isal(const std::uint8_t* data, std::size_t size, int level, bool last,
                         std::vector<std::uint8_t>& out, std::size_t offset) {
  static constexpr std::size_t kLevelBuffer[] = {ISAL_DEF_LVL0_DEFAULT, ISAL_DEF_LVL1_DEFAULT,
                                                 ISAL_DEF_LVL2_DEFAULT, ISAL_DEF_LVL3_DEFAULT};
  thread_local std::vector<std::uint8_t> level_buffer;
  level_buffer.resize(kLevelBuffer[level]);
  isal_zstream stream{};
  isal_deflate_init(&stream);
  stream.level = static_cast<std::uint32_t>(level);
  stream.level_buf = level_buffer.data();
  stream.level_buf_size = static_cast<std::uint32_t>(level_buffer.size());
  stream.gzip_flag = IGZIP_DEFLATE;
  stream.flush = last ? NO_FLUSH : SYNC_FLUSH;
  stream.end_of_stream = last ? 1 : 0;
  stream.next_in = const_cast<std::uint8_t*>(data);
  stream.avail_in = static_cast<std::uint32_t>(size);
  reserve_bytes(out, offset + segment_bound(size));
  std::size_t written = offset;
  for (;;) {
    stream.next_out = out.data() + written;
    stream.avail_out = static_cast<std::uint32_t>(out.size() - written);
    const int status = isal_deflate(&stream);
    if (status != COMP_OK) {
      throw Error("deflate (ISA-L level " + std::to_string(level) + ")",
                  "failed with status " + std::to_string(status));
    }
    written = static_cast<std::size_t>(stream.next_out - out.data());
    const bool done =
        stream.avail_in == 0 && (last ? stream.internal_state.state == ZSTATE_END
                                      : stream.internal_state.state == ZSTATE_NEW_HDR);
    if (done) break;
    out.resize(out.size() * 2);
  }
  return written;
}

std::size_t deflate_zlib(const std::uint8_t* data, std::size_t size, int level, bool last,
                         std::vector<std::uint8_t>& out, std::size_t offset) {
  z_stream stream{};
  if (deflateInit2(&stream, level, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
    throw Error("deflate (zlib level " + std::to_string(level) + ")", "cannot start");
  }
  reserve_bytes(out, offset + deflateBound(&stream, static_cast<uLong>(size)) + 16);
  stream.next_in = const_cast<Bytef*>(data);
  stream.avail_in = static_cast<uInt>(size);
  stream.next_out = out.data() + offset;
  stream.avail_out = static_cast<uInt>(out.size() - offset);
  const int status = deflate(&stream, last ? Z_FINISH : Z_SYNC_FLUSH);
  const bool done = last ? status == Z_STREAM_END : (status == Z_OK && stream.avail_in == 0);
  const std::size_t written = stream.total_out;
  deflateEnd(&stream);
  if (!done) {
    throw Error("deflate (zlib level " + std::to_string(level) + ")",
                "failed with status " + std::to_string(status));
  }
  return offset + written;
}

}  // namespace

std::size_t deflate_segment(const std::uint8_t* data, std::size_t size, int level, bool last,
                            std::vector<std::uint8_t>& out, std::size_t offset) {
  if (level < kMinDeflateLevel || level > kMaxDeflateLevel) {
    throw Error("deflate level " + std::to_string(level),
                "must be from " + std::to_string(kMinDeflateLevel) + " to " +
                    std::to_string(kMaxDeflateLevel));
  }
  if (level >= 1 && level <= 3) {
    return deflate_isal(data, size, level, last, out, offset);
  }
  return deflate_zlib(data, size, level, last, out, offset);
}

}  // namespace texgen::core::detail
