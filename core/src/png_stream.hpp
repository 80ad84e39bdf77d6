#pragma once
// A PNG file written band by band: bands of rows are filtered and deflated independently
// (in parallel), each becoming one IDAT chunk, and appended in order. The result is a plain
// PNG (one zlib stream split over IDAT chunks) that every reader opens.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "png_filter.hpp"

namespace texgen::core::detail {

/// What a PNG holds and how it is compressed.
struct PngLayout {
  int width = 0;                        ///< pixels, >= 1
  int height = 0;                       ///< pixels, >= 1
  int channels = 1;                     ///< 1 (grey) or 3 (RGB)
  int bytes_per_channel = 1;            ///< 1 (8-bit) or 2 (16-bit, big-endian as PNG stores it)
  bool srgb = false;                    ///< sRGB chunks (else gAMA 1.0: linear)
  std::string color_space;              ///< "oiio:ColorSpace" text chunk: "sRGB" or "Linear"
  PngFilter filter = PngFilter::paeth;  ///< every row's filter but a band's first (sub)
  int level = 1;                        ///< deflate level, see deflate_segment

  std::size_t row_bytes() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(channels) *
           static_cast<std::size_t>(bytes_per_channel);
  }
};

/// One band, ready to append: its IDAT chunk and the Adler-32 of its uncompressed data.
/// The buffers are reused from band to band (they only grow).
struct PngBand {
  std::vector<std::uint8_t> chunk;  ///< [0, chunk_bytes): length, "IDAT", data, CRC
  std::size_t chunk_bytes = 0;
  std::uint32_t adler = 1;            ///< Adler-32 of the filtered rows
  std::size_t filtered_bytes = 0;     ///< rows * (row_bytes + 1)
  std::vector<std::uint8_t> scratch;  ///< filtered rows
};

/// Filters and deflates `rows` encoded rows (row_bytes() each, contiguous) into `band`.
/// The band's first row uses the sub filter, so bands need nothing from each other.
/// `last` ends the zlib stream. Thread-safe.
void encode_png_band(const PngLayout& layout, const std::uint8_t* rows, int row_count, bool last,
                     PngBand& band);

/// The file: header chunks on open, bands appended in order, the trailer on finish.
class PngStream {
 public:
  /// Creates `path` and writes the signature, IHDR, colour chunks and the zlib header.
  /// Throws core::Error naming `reported_path`.
  PngStream(const std::filesystem::path& path, const PngLayout& layout,
            std::filesystem::path reported_path);
  ~PngStream();
  PngStream(const PngStream&) = delete;
  PngStream& operator=(const PngStream&) = delete;

  /// Appends the next band's chunk (bands in order, the last one encoded with last = true).
  void append(const PngBand& band);

  /// Hands the buffered bytes to the operating system. Throws core::Error.
  void flush();

  /// Writes the Adler-32 and IEND, closes the file and returns its size in bytes.
  std::uint64_t finish();

 private:
  void write(const void* data, std::size_t size);
  void write_chunk(const char* type, const std::vector<std::uint8_t>& data);

  std::FILE* file_ = nullptr;
  std::filesystem::path reported_path_;
  std::uint32_t adler_ = 1;
  std::uint64_t bytes_ = 0;
};

}  // namespace texgen::core::detail
