// ExrStream: scanlines appended through OIIO's OpenEXR writer.

#include "exr_stream.hpp"

#include <algorithm>
#include <system_error>

#include "texgen/core/error.hpp"

namespace texgen::core::detail {

namespace {

std::string or_unknown(std::string message) {
  return message.empty() ? std::string("unknown OpenImageIO error") : message;
}

}  // namespace

bool is_exr_compression(const std::string& name) {
  return std::find(std::begin(kExrCompressions), std::end(kExrCompressions), name) !=
         std::end(kExrCompressions);
}

ExrStream::ExrStream(const std::filesystem::path& path, int width, int height,
                     const std::string& compression, std::filesystem::path reported_path)
    : path_(path), reported_path_(std::move(reported_path)) {
  if (!is_exr_compression(compression)) {
    throw Error("EXR compression \"" + compression + "\"",
                "must be one of none, rle, zips, zip, piz");
  }
  output_ = OIIO::ImageOutput::create("openexr");
  if (!output_) {
    throw Error(reported_path_.string(), "OpenImageIO cannot write openexr: " + OIIO::geterror());
  }
  OIIO::ImageSpec spec(width, height, 1, OIIO::TypeDesc::FLOAT);
  spec.attribute("oiio:ColorSpace", "Linear");
  spec.attribute("compression", compression);
  spec.attribute("DateTime", "");  // otherwise OIIO stamps the time: same input, same bytes
  if (!output_->open(path.string(), spec)) {
    throw Error(reported_path_.string(), "cannot create: " + or_unknown(output_->geterror()));
  }
}

ExrStream::~ExrStream() {
  if (output_) output_->close();
}

void ExrStream::append(int y, int rows, const float* values) {
  if (!output_->write_scanlines(y, y + rows, 0, OIIO::TypeDesc::FLOAT, values)) {
    throw Error(reported_path_.string(), "cannot write: " + or_unknown(output_->geterror()));
  }
}

std::uint64_t ExrStream::finish() {
  const bool closed = output_->close();
  std::string message = closed ? std::string() : output_->geterror();
  output_.reset();
  if (!closed) {
    throw Error(reported_path_.string(), "cannot finish: " + or_unknown(message));
  }
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path_, error);
  return error ? 0 : static_cast<std::uint64_t>(size);
}

}  // namespace texgen::core::detail
