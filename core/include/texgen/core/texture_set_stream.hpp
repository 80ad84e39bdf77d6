#pragma once
/// \file
/// Writing a texture set band by band, so its maps need never be whole in memory: bands of
/// rows are encoded and compressed in parallel (TBB) and appended to the files in order.
/// The files are byte-identical whatever the thread count: the band split depends only on
/// the image width.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "texgen/core/texture_set.hpp"

namespace texgen::core {

class StagedFiles;

/// Rows [y, y + rows) of a set's float maps, each row-major and `width` texels wide:
/// colour 3 floats a texel (linear RGB), height 1 (object units), normal 3 (unit vector).
struct MapRows {
  int y = 0;
  int rows = 0;
  const float* color = nullptr;
  const float* height = nullptr;
  const float* normal = nullptr;
};

/// Float storage a band producer may fill (see stream_texture_set); reused between bands.
struct BandStorage {
  std::vector<float> color, height, normal;
};

/// The four map files of one set, open for band-by-band writing as temporaries of a
/// StagedFiles. Single-threaded itself; stream_texture_set drives it in parallel.
class TextureSetStream {
 public:
  /// Stages and creates `<name>_basecolor.png`, `_height.png`, `_normal.png` and
  /// `_displacement.exr` for a `width` x `height` set (each 1..32768) whose heights lie in
  /// [-amplitude, amplitude] object units. The folder must exist. Throws core::Error for
  /// bad options or a file that cannot be created.
  TextureSetStream(StagedFiles& staged, std::string name, int width, int height, float amplitude,
                   const TextureSetWriteOptions& options);
  ~TextureSetStream();
  TextureSetStream(const TextureSetStream&) = delete;
  TextureSetStream& operator=(const TextureSetStream&) = delete;

  int width() const;
  int height() const;
  /// Rows in every band but possibly the last: max(8, 65536 / width), at most height.
  int band_rows() const;
  /// Number of bands: ceil(height / band_rows()).
  int band_count() const;

  /// Closes the maps and writes the manifest `<name>.json` (a marker of `staged`): `manifest`
  /// plus "files", "file_bytes", "compression", "color_spaces", "height_encoding" and
  /// "normal_convention", and returns what it wrote. Call after every band was written.
  /// Throws core::Error.
  nlohmann::json finish(nlohmann::json manifest);

  struct Impl;

 private:
  friend void stream_texture_set(
      TextureSetStream& stream,
      const std::function<MapRows(int y, int rows, BandStorage& storage)>& produce);
  std::unique_ptr<Impl> impl_;
};

/// Writes every band of `stream`: `produce(y, rows, storage)` returns rows [y, y + rows) of
/// the maps (pointing into `storage`, which it may resize and fill, or elsewhere) and is
/// called concurrently for different bands. Each band is encoded and compressed as soon as it
/// is produced, in parallel, and appended in order; about two bands per worker thread are
/// alive at once. Runs in the caller's task arena. Throws what `produce` or a write throws.
void stream_texture_set(
    TextureSetStream& stream,
    const std::function<MapRows(int y, int rows, BandStorage& storage)>& produce);

}  // namespace texgen::core
