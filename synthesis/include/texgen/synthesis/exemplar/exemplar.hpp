#pragma once
/// \file
/// The sample a texture is synthesised from: a colour image and, optionally, companion maps
/// of the same size (height, tangent-space normal) that are transferred with it.

#include <filesystem>
#include <optional>
#include <string>

#include <OpenImageIO/imagebuf.h>

namespace texgen::synthesis {

/// An exemplar in memory. Every map has the same width and height.
struct Exemplar {
  std::string name = "exemplar";  ///< file stem of the colour image, for the manifest
  /// 3 float channels, the image's encoded (display, sRGB) values in [0,1]: the space the
  /// neighbourhoods are matched in and the quality figures are measured in. A 1-channel
  /// (grey) image is stored with its value in all three channels.
  OIIO::ImageBuf color;
  /// 1 float channel in [0,1] (0.5 = mid level), or empty when no height map was given.
  OIIO::ImageBuf height;
  /// 3 float channels, unit tangent-space normals (OpenGL: +Y up), or empty.
  OIIO::ImageBuf normal;

  int width() const { return color.spec().width; }
  int height_px() const { return color.spec().height; }
  bool has_height() const { return height.initialized(); }
  bool has_normal() const { return normal.initialized(); }
};

/// Where an exemplar's maps come from.
struct ExemplarFiles {
  std::filesystem::path color;                  ///< any image OIIO reads (PNG, JPEG, EXR...)
  std::optional<std::filesystem::path> height;  ///< grey (or its first channel is used)
  std::optional<std::filesystem::path> normal;  ///< RGB-encoded: n = 2 * rgb - 1
};

/// Reads the maps. Throws core::Error naming the file when it is unreadable, empty, not
/// 2D, when its header declares more pixels than this machine's memory holds (checked
/// before decoding; the message gives the figure), or when a companion map's size differs
/// from the colour image's (the message gives both sizes).
Exemplar load_exemplar(const ExemplarFiles& files);

/// Builds an exemplar from an image already in memory (1 or more channels; channels beyond
/// the third are ignored, 1 or 2 channels are read as grey). Throws core::Error for an
/// empty image.
Exemplar make_exemplar(const OIIO::ImageBuf& image, std::string name = "exemplar");

}  // namespace texgen::synthesis
