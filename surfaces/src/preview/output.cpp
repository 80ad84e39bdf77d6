// Preview files: PNG (8-bit sRGB) or EXR (float linear), AOVs beside them, all staged.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>

#include <OpenImageIO/imageio.h>

#include "texgen/core/error.hpp"
#include "texgen/surfaces/preview/output.hpp"

namespace texgen::surfaces {

namespace {

namespace fs = std::filesystem;

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

float srgb_encode(float linear) {
  const double c = std::clamp(static_cast<double>(linear), 0.0, 1.0);
  if (!(c > 0.0)) return 0.0f;  // also NaN
  return static_cast<float>(c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055);
}

void write_image(const OIIO::ImageBuf& image, const fs::path& temporary, const fs::path& final,
                 bool png) {
  auto output = OIIO::ImageOutput::create(png ? "png" : "openexr");
  if (!output) throw core::Error(final.string(), "OpenImageIO cannot write this format");
  OIIO::ImageSpec spec = image.spec();
  std::vector<float> values(static_cast<std::size_t>(spec.width) *
                            static_cast<std::size_t>(spec.height) *
                            static_cast<std::size_t>(spec.nchannels));
  image.get_pixels(image.roi(), OIIO::TypeDesc::FLOAT, values.data());
  if (png) {
    for (float& v : values) v = srgb_encode(v);
    spec.set_format(OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");
    // Previews are looked at, not archived: zlib level 1 writes a 512^2 frame about 4x
    // faster than the default 6 for files about a fifth larger.
    spec.attribute("png:compressionLevel", 1);
  } else {
    spec.set_format(OIIO::TypeDesc::FLOAT);
    spec.attribute("oiio:ColorSpace", "Linear");
    spec.attribute("compression", "zip");
    spec.attribute("DateTime", "");
  }
  if (!output->open(temporary.string(), spec)) {
    throw core::Error(final.string(), "cannot create: " + output->geterror());
  }
  const bool written = output->write_image(OIIO::TypeDesc::FLOAT, values.data());
  const bool closed = output->close();
  if (!written || !closed) throw core::Error(final.string(), "cannot write: " + output->geterror());
}

struct NamedImage {
  const OIIO::ImageBuf* image;
  const char* suffix;
};

std::vector<NamedImage> aov_images(const PreviewFrame& frame) {
  std::vector<NamedImage> images;
  if (frame.normal.initialized()) images.push_back({&frame.normal, "_normal.exr"});
  if (frame.uv.initialized()) images.push_back({&frame.uv, "_uv.exr"});
  if (frame.depth.initialized()) images.push_back({&frame.depth, "_depth.exr"});
  if (frame.albedo.initialized()) images.push_back({&frame.albedo, "_albedo.exr"});
  return images;
}

}  // namespace

void check_preview_path(const fs::path& path) {
  const std::string ext = lower_extension(path);
  if (ext != ".png" && ext != ".exr") {
    throw core::Error(path.string(), "the preview must be a .png (sRGB) or .exr (linear) file");
  }
}

std::vector<fs::path> preview_file_paths(const fs::path& path, const PreviewFrame& frame) {
  std::vector<fs::path> paths{path};
  for (const NamedImage& aov : aov_images(frame)) {
    paths.push_back(path.parent_path() / (path.stem().string() + aov.suffix));
  }
  return paths;
}

void stage_preview(const PreviewFrame& frame, const fs::path& path, core::StagedFiles& staged) {
  check_preview_path(path);
  if (!frame.color.initialized()) throw core::Error(path.string(), "nothing was rendered");
  const std::vector<fs::path> paths = preview_file_paths(path, frame);
  const std::vector<NamedImage> aovs = aov_images(frame);
  const bool png = lower_extension(path) == ".png";
  write_image(frame.color, staged.stage(path.filename().string()), path, png);
  for (std::size_t i = 0; i < aovs.size(); ++i) {
    write_image(*aovs[i].image, staged.stage(paths[i + 1].filename().string()), paths[i + 1],
                false);
  }
}

void write_preview(const PreviewFrame& frame, const fs::path& path) {
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  core::StagedFiles staged(folder);
  stage_preview(frame, path, staged);
  staged.commit();
}

PreviewFrame side_by_side(std::span<const PreviewFrame> frames) {
  if (frames.empty()) throw core::Error("contact sheet", "has no images");
  const int height = frames.front().color.spec().height;
  int width = 0;
  for (const PreviewFrame& f : frames) {
    if (f.color.spec().height != height) {
      throw core::Error("contact sheet", "every image must have the same height");
    }
    width += f.color.spec().width;
  }
  PreviewFrame sheet;
  sheet.color.reset(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT));
  int x = 0;
  for (const PreviewFrame& f : frames) {
    const OIIO::ROI roi = f.color.roi();
    std::vector<float> pixels(roi.npixels() * 3);
    f.color.get_pixels(roi, OIIO::TypeDesc::FLOAT, pixels.data());
    OIIO::ROI target(x, x + roi.width(), 0, height, 0, 1, 0, 3);
    sheet.color.set_pixels(target, OIIO::TypeDesc::FLOAT, pixels.data());
    x += roi.width();
    sheet.stats.primary_rays += f.stats.primary_rays;
    sheet.stats.shadow_rays += f.stats.shadow_rays;
    sheet.stats.seconds += f.stats.seconds;
  }
  return sheet;
}

}  // namespace texgen::surfaces
