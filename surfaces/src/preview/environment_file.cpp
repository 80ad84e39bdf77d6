// Environment map files: the header's memory check, then the decode to linear RGB floats.

#include "texgen/surfaces/preview/environment_file.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

#include "texgen/core/error.hpp"
#include "texgen/core/memory_budget.hpp"
#include "texgen/core/srgb.hpp"

namespace texgen::surfaces {

OIIO::ImageBuf load_environment(const std::string& path) {
  OIIO::ImageBuf file(path);
  const OIIO::ImageSpec& header = file.spec();  // the header only, before decoding
  core::require_image_memory(path, header.width, header.height, header.depth, header.nchannels);
  // The file's own pixel type: once read as float, the buffer's spec says float.
  const OIIO::TypeDesc stored = header.format;
  if (!file.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
    throw core::Error(path, "cannot read the environment map: " + file.geterror());
  }
  if (file.nchannels() < 3) throw core::Error(path, "the environment map must be RGB");
  OIIO::ImageBuf linear(
      OIIO::ImageSpec(file.spec().width, file.spec().height, 3, OIIO::TypeDesc::FLOAT));
  std::vector<float> values(static_cast<std::size_t>(file.spec().width) *
                            static_cast<std::size_t>(file.spec().height) * 3);
  OIIO::ROI rgb = file.roi();
  rgb.chbegin = 0;
  rgb.chend = 3;
  file.get_pixels(rgb, OIIO::TypeDesc::FLOAT, values.data());
  if (stored == OIIO::TypeDesc::UINT8 || stored == OIIO::TypeDesc::UINT16) {
    for (float& v : values) v = static_cast<float>(core::srgb_to_linear(static_cast<double>(v)));
  }
  linear.set_pixels(linear.roi(), OIIO::TypeDesc::FLOAT, values.data());
  return linear;
}

}  // namespace texgen::surfaces
