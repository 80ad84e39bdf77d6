// write_texture_set: validates an in-memory texture set and writes it through a
// TextureSetStream, its bands pointing straight into the maps (no copies).

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <system_error>

#include "texgen/core/error.hpp"
#include "texgen/core/staged_files.hpp"
#include "texgen/core/texture_set.hpp"
#include "texgen/core/texture_set_stream.hpp"

namespace texgen::core {

namespace {

void check_map(const OIIO::ImageBuf& map, const char* which, int channels) {
  if (!map.initialized()) {
    throw Error(std::string("texture set ") + which + " map", "the map is empty");
  }
  if (map.nchannels() != channels) {
    throw Error(std::string("texture set ") + which + " map",
                "has " + std::to_string(map.nchannels()) + " channels, expected " +
                    std::to_string(channels));
  }
}

void check_texture_set(const TextureSet& set) {
  check_texture_set_name(set.name);
  check_map(set.basecolor, "basecolor", 3);
  check_map(set.height, "height", 1);
  check_map(set.normal, "normal", 3);
  const OIIO::ROI size = set.basecolor.roi();
  for (const OIIO::ImageBuf* map : {&set.height, &set.normal}) {
    if (map->roi().width() != size.width() || map->roi().height() != size.height()) {
      throw Error("texture set '" + set.name + "'", "its maps differ in size");
    }
  }
  if (!std::isfinite(set.height_amplitude) || set.height_amplitude < 0.0f) {
    throw Error(
        "texture set '" + set.name + "' height amplitude",
        "must be a finite number >= 0 (object units), got " + std::to_string(set.height_amplitude));
  }
}

/// The map's float pixels, contiguous: its own when it holds them so, else a float copy.
struct FloatPixels {
  const float* data = nullptr;
  OIIO::ImageBuf copy;
};

FloatPixels float_pixels(const OIIO::ImageBuf& map, const char* which) {
  FloatPixels pixels;
  const OIIO::ImageSpec& spec = map.spec();
  const bool contiguous =
      map.localpixels() != nullptr && spec.format == OIIO::TypeDesc::FLOAT &&
      map.pixel_stride() == static_cast<OIIO::stride_t>(spec.pixel_bytes()) &&
      map.scanline_stride() == static_cast<OIIO::stride_t>(spec.scanline_bytes());
  if (contiguous) {
    pixels.data = static_cast<const float*>(map.localpixels());
    return pixels;
  }
  OIIO::ImageSpec float_spec(spec.width, spec.height, spec.nchannels, OIIO::TypeDesc::FLOAT);
  pixels.copy.reset(float_spec);
  if (!pixels.copy.copy_pixels(map)) {
    throw Error(std::string("texture set ") + which + " map", "cannot read its pixels");
  }
  pixels.data = static_cast<const float*>(pixels.copy.localpixels());
  return pixels;
}

}  // namespace

void check_texture_set_name(const std::string& name) {
  if (name.empty() || name == "." || name == ".." ||
      name.find_first_of(std::string("/\\\0", 3)) != std::string::npos) {
    throw Error("texture set name '" + name + "'",
                "must be a plain, non-empty file name without '/' or '\\'");
  }
}

void prepare_output_folder(const std::filesystem::path& dir) {
  std::error_code error;
  if (std::filesystem::exists(dir, error) && !std::filesystem::is_directory(dir, error)) {
    throw Error(dir.string(), "the output path exists and is not a folder");
  }
  std::filesystem::create_directories(dir, error);
  if (error) {
    throw Error(dir.string(), "cannot create the output folder: " + error.message());
  }
  if (access(dir.c_str(), W_OK | X_OK) != 0) {
    throw Error(dir.string(),
                std::string("cannot write in the output folder: ") + std::strerror(errno));
  }
}

void stage_texture_set(const TextureSet& set, StagedFiles& staged,
                       const TextureSetWriteOptions& options) {
  check_texture_set(set);
  check_write_options(options);
  const OIIO::ROI roi = set.basecolor.roi();
  const FloatPixels color = float_pixels(set.basecolor, "basecolor");
  const FloatPixels height = float_pixels(set.height, "height");
  const FloatPixels normal = float_pixels(set.normal, "normal");
  TextureSetStream stream(staged, set.name, roi.width(), roi.height(), set.height_amplitude,
                          options);
  const auto width = static_cast<std::size_t>(roi.width());
  stream_texture_set(stream, [&](int y, int rows, BandStorage&) {
    (void)rows;
    const std::size_t first = static_cast<std::size_t>(y) * width;
    return MapRows{y, rows, color.data + 3 * first, height.data + first, normal.data + 3 * first};
  });
  stream.finish(set.manifest);
}

void write_texture_set(const TextureSet& set, const std::filesystem::path& dir,
                       const TextureSetWriteOptions& options) {
  check_texture_set(set);
  check_write_options(options);
  prepare_output_folder(dir);
  StagedFiles staged(dir);
  stage_texture_set(set, staged, options);
  staged.commit();
}

}  // namespace texgen::core
