#pragma once
// A one-channel float OpenEXR file written band by band through OIIO's ImageOutput
// (write_scanlines), so no whole image is held for it.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include <OpenImageIO/imageio.h>

namespace texgen::core::detail {

/// OpenEXR compressions offered: all lossless for 32-bit float.
inline constexpr const char* kExrCompressions[] = {"none", "rle", "zips", "zip", "piz"};

/// True when `name` is one of kExrCompressions.
bool is_exr_compression(const std::string& name);

class ExrStream {
 public:
  /// Creates `path`: `width` x `height` pixels, one float channel "Y", linear, compressed
  /// with `compression` (one of kExrCompressions), no time stamp (same input, same bytes).
  /// Throws core::Error naming `reported_path`.
  ExrStream(const std::filesystem::path& path, int width, int height,
            const std::string& compression, std::filesystem::path reported_path);
  ~ExrStream();
  ExrStream(const ExrStream&) = delete;
  ExrStream& operator=(const ExrStream&) = delete;

  /// Writes rows [y, y + rows) (`width` floats each, contiguous); rows in order.
  void append(int y, int rows, const float* values);

  /// Closes the file and returns its size in bytes.
  std::uint64_t finish();

 private:
  std::unique_ptr<OIIO::ImageOutput> output_;
  std::filesystem::path path_;
  std::filesystem::path reported_path_;
};

}  // namespace texgen::core::detail
