#pragma once
/// \file
/// `--region x,y,w,h`: a pixel rectangle of the full image.

#include <string>

#include "texgen/core/tile_domain.hpp"

namespace texgen::cli {

/// Parses "x,y,w,h" (four integers, origin top-left, pixels). Throws core::Error for any
/// other form. Whether the region lies inside the image is checked against the size by
/// check_region_inside.
core::PixelRegion parse_region(const std::string& text);

/// Throws core::Error unless `region` has width, height >= 1 and lies inside a `size` x
/// `size` image.
void check_region_inside(const core::PixelRegion& region, int size);

}  // namespace texgen::cli
