#pragma once
// Writes one image file through OIIO's ImageOutput, to any path (temporary names included).

#include <filesystem>
#include <string>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/typedesc.h>

namespace texgen::core::detail {

/// How one map is stored.
struct ImageFileFormat {
  std::string format_name;    ///< OIIO format: "png", "openexr"
  OIIO::TypeDesc pixel_type;  ///< stored type: UINT8, UINT16, FLOAT
  std::string color_space;    ///< "oiio:ColorSpace" metadata: "sRGB" or "Linear"
};

/// Sets `spec`'s stored type and the file attributes every map of `format` is written with
/// (colour space, compression, no time stamp), so files written row by row (a stitch) match
/// files written whole byte for byte.
void apply_file_attributes(OIIO::ImageSpec& spec, const ImageFileFormat& format);

/// Writes `image` to `path` in `format`. Throws core::Error naming `reported_path` (the file
/// the user will see) and OIIO's error.
void write_image_file(const OIIO::ImageBuf& image, const std::filesystem::path& path,
                      const ImageFileFormat& format, const std::filesystem::path& reported_path);

}  // namespace texgen::core::detail
