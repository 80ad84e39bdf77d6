// PngStream and encode_png_band: the PNG container (PNG spec, 2nd edition) around
// independently deflated bands; zlib supplies CRC-32 and Adler-32 (and their combination).

#include "png_stream.hpp"

#include <zlib.h>

#include <cerrno>
#include <cstring>

#include "deflate_segment.hpp"
#include "texgen/core/error.hpp"

namespace texgen::core::detail {

namespace {

void put32(std::vector<std::uint8_t>& out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) {
    out.push_back(static_cast<std::uint8_t>((value >> shift) & 0xffu));
  }
}

/// length + type + data + CRC of one chunk.
std::vector<std::uint8_t> chunk(const char* type, const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> out;
  out.reserve(size + 12);
  put32(out, static_cast<std::uint32_t>(size));
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + size);
  const uLong crc = crc32(crc32(0L, Z_NULL, 0), out.data() + 4, static_cast<uInt>(size + 4));
  put32(out, static_cast<std::uint32_t>(crc));
  return out;
}

std::vector<std::uint8_t> ihdr(const PngLayout& layout) {
  std::vector<std::uint8_t> data;
  put32(data, static_cast<std::uint32_t>(layout.width));
  put32(data, static_cast<std::uint32_t>(layout.height));
  data.push_back(static_cast<std::uint8_t>(8 * layout.bytes_per_channel));  // bit depth
  data.push_back(layout.channels == 3 ? 2 : 0);  // colour type: RGB or grey
  data.push_back(0);                             // deflate
  data.push_back(0);                             // adaptive filtering
  data.push_back(0);                             // not interlaced
  return data;
}

}  // namespace

void encode_png_band(const PngLayout& layout, const std::uint8_t* rows, int row_count, bool last,
                     PngBand& band) {
  const std::size_t row_bytes = layout.row_bytes();
  const auto bpp = static_cast<std::size_t>(layout.channels) *
                   static_cast<std::size_t>(layout.bytes_per_channel);
  const auto count = static_cast<std::size_t>(row_count);
  band.filtered_bytes = count * (row_bytes + 1);
  if (band.scratch.size() < band.filtered_bytes) band.scratch.resize(band.filtered_bytes);
  for (std::size_t r = 0; r < count; ++r) {
    const std::uint8_t* row = rows + r * row_bytes;
    const std::uint8_t* previous = r == 0 ? nullptr : row - row_bytes;
    filter_png_row(r == 0 ? PngFilter::sub : layout.filter, row, previous, row_bytes, bpp,
                   band.scratch.data() + r * (row_bytes + 1));
  }
  band.adler = static_cast<std::uint32_t>(
      adler32_z(adler32(0L, Z_NULL, 0), band.scratch.data(), band.filtered_bytes));
  // The chunk is built in place: length and type, the deflated rows, the CRC.
  const std::size_t end =
      deflate_segment(band.scratch.data(), band.filtered_bytes, layout.level, last, band.chunk, 8);
  if (band.chunk.size() < end + 4) band.chunk.resize(end + 4);
  std::uint8_t* bytes = band.chunk.data();
  const std::size_t size = end - 8;
  for (int i = 0; i < 4; ++i) {
    bytes[i] = static_cast<std::uint8_t>((size >> (24 - 8 * i)) & 0xffu);
  }
  std::memcpy(bytes + 4, "IDAT", 4);
  const auto crc = static_cast<std::uint32_t>(crc32_z(crc32(0L, Z_NULL, 0), bytes + 4, size + 4));
  for (int i = 0; i < 4; ++i) {
    bytes[end + static_cast<std::size_t>(i)] =
        static_cast<std::uint8_t>((crc >> (24 - 8 * i)) & 0xffu);
  }
  band.chunk_bytes = end + 4;
}

PngStream::PngStream(const std::filesystem::path& path, const PngLayout& layout,
                     std::filesystem::path reported_path)
    : reported_path_(std::move(reported_path)) {
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) {
    throw Error(reported_path_.string(), std::string("cannot create: ") + std::strerror(errno));
  }
  static constexpr std::uint8_t kSignature[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  write(kSignature, sizeof kSignature);
  write_chunk("IHDR", ihdr(layout));
  if (layout.srgb) {
    write_chunk("gAMA", {0x00, 0x00, 0xb1, 0x8f});  // 1 / 2.2 as the sRGB chunk implies
    write_chunk("sRGB", {0x00});                    // perceptual intent
    // The sRGB primaries and D65 white point, x 100000 (PNG spec 11.3.3.5).
    write_chunk("cHRM", {0x00, 0x00, 0x7a, 0x26, 0x00, 0x00, 0x80, 0x84, 0x00, 0x00, 0xfa,
                         0x00, 0x00, 0x00, 0x80, 0xe8, 0x00, 0x00, 0x75, 0x30, 0x00, 0x00,
                         0xea, 0x60, 0x00, 0x00, 0x3a, 0x98, 0x00, 0x00, 0x17, 0x70});
  } else {
    write_chunk("gAMA", {0x00, 0x01, 0x86, 0xa0});  // gamma 1.0: linear
  }
  std::vector<std::uint8_t> text(std::begin("oiio:ColorSpace"), std::end("oiio:ColorSpace"));
  text.insert(text.end(), layout.color_space.begin(), layout.color_space.end());
  write_chunk("tEXt", text);
  // zlib header: deflate, 32 KiB window, no dictionary, check bits (RFC 1950).
  write_chunk("IDAT", {0x78, 0x01});
}

PngStream::~PngStream() {
  if (file_ != nullptr) std::fclose(file_);
}

void PngStream::write(const void* data, std::size_t size) {
  if (size > 0 && std::fwrite(data, 1, size, file_) != size) {
    throw Error(reported_path_.string(), std::string("cannot write: ") + std::strerror(errno));
  }
  bytes_ += size;
}

void PngStream::write_chunk(const char* type, const std::vector<std::uint8_t>& data) {
  const std::vector<std::uint8_t> bytes = chunk(type, data.data(), data.size());
  write(bytes.data(), bytes.size());
}

void PngStream::append(const PngBand& band) {
  write(band.chunk.data(), band.chunk_bytes);
  adler_ = static_cast<std::uint32_t>(
      adler32_combine(adler_, band.adler, static_cast<z_off_t>(band.filtered_bytes)));
}

void PngStream::flush() {
  if (std::fflush(file_) != 0) {
    throw Error(reported_path_.string(), std::string("cannot write: ") + std::strerror(errno));
  }
}

std::uint64_t PngStream::finish() {
  std::vector<std::uint8_t> adler;
  put32(adler, adler_);
  write_chunk("IDAT", adler);
  write_chunk("IEND", {});
  std::FILE* file = file_;
  file_ = nullptr;
  if (std::fclose(file) != 0) {
    throw Error(reported_path_.string(), std::string("cannot finish: ") + std::strerror(errno));
  }
  return bytes_;
}

}  // namespace texgen::core::detail
