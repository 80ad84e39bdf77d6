// One image, one file, through OIIO's ImageOutput.

#include "image_file.hpp"

#include <OpenImageIO/imageio.h>

#include "texgen/core/error.hpp"

namespace texgen::core::detail {

namespace {

std::string or_unknown(std::string message) {
  return message.empty() ? std::string("unknown OpenImageIO error") : message;
}

}  // namespace

void apply_file_attributes(OIIO::ImageSpec& spec, const ImageFileFormat& format) {
  spec.set_format(format.pixel_type);
  spec.attribute("oiio:ColorSpace", format.color_space);
  if (format.format_name == "png") {
    // zlib level 3 instead of the default 6: measured at 2048^2, about half the encode time
    // for maps ~2-25% larger.
    spec.attribute("png:compressionLevel", 3);
  }
  if (format.format_name == "openexr") {
    spec.attribute("compression", "zip");
    spec.attribute("DateTime", "");  // otherwise OIIO stamps the time: same input, same bytes
  }
}

void write_image_file(const OIIO::ImageBuf& image, const std::filesystem::path& path,
                      const ImageFileFormat& format, const std::filesystem::path& reported_path) {
  auto output = OIIO::ImageOutput::create(format.format_name);
  if (!output) {
    throw Error(reported_path.string(),
                "OpenImageIO cannot write " + format.format_name + ": " + OIIO::geterror());
  }
  OIIO::ImageSpec spec = image.spec();
  apply_file_attributes(spec, format);
  if (!output->open(path.string(), spec)) {
    throw Error(reported_path.string(), "cannot create: " + or_unknown(output->geterror()));
  }
  const bool written = image.write(output.get());
  const bool closed = output->close();
  if (!written) {
    std::string message = image.geterror();
    throw Error(reported_path.string(),
                "cannot write: " + or_unknown(message.empty() ? output->geterror() : message));
  }
  if (!closed) {
    throw Error(reported_path.string(), "cannot finish: " + or_unknown(output->geterror()));
  }
}

}  // namespace texgen::core::detail
