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

/// Writes `image` to `path` in `format`. Throws core::Error naming `reported_path` (the file
/// the user will see) and OIIO's error.
void write_image_file(const OIIO::ImageBuf& image, const std::filesystem::path& path,
                      const ImageFileFormat& format, const std::filesystem::path& reported_path);

}  // namespace texgen::core::detail
