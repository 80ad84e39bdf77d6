#pragma once
/// \file
/// Reading an environment map file (`texgen preview --env`), outside data like any image.

#include <string>

#include <OpenImageIO/imagebuf.h>

namespace texgen::surfaces {

/// The image file at `path` as linear RGB floats (its first three channels): 8- and 16-bit
/// files are taken as sRGB, float files as linear. The header's size is checked against the
/// memory it would need before anything is decoded. Throws core::Error naming `path` for a
/// file that cannot be read, is too large, or has fewer than three channels.
OIIO::ImageBuf load_environment(const std::string& path);

}  // namespace texgen::surfaces
