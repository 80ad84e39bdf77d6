#pragma once
// How the in-memory maps of a texture set become the values stored in its files.

#include <OpenImageIO/imagebuf.h>

namespace texgen::core::detail {

/// sRGB transfer function (IEC 61966-2-1) of a linear value, clamped to [0,1]; NaN -> 0.
float linear_to_srgb(float linear);

/// Height map value: 0.5 + height / (2 * amplitude), clamped to [0,1]; 0.5 when amplitude is 0.
float encode_height(float height, float amplitude);

/// Normal map value of one component in [-1,1]: n * 0.5 + 0.5, clamped to [0,1].
float encode_normal_component(float component);

// The maps below are stored in their file's pixel type, OIIO rounding each value to the
// nearest step, so they are as small as the files they become.

/// 8-bit image of the sRGB-encoded colours of `linear_rgb` (3 channels).
OIIO::ImageBuf encode_basecolor(const OIIO::ImageBuf& linear_rgb);

/// 16-bit image of encode_height() applied to `height` (1 channel, object units).
OIIO::ImageBuf encode_height_map(const OIIO::ImageBuf& height, float amplitude);

/// 8-bit image of encode_normal_component() applied to `normal` (3 channels).
OIIO::ImageBuf encode_normal_map(const OIIO::ImageBuf& normal);

}  // namespace texgen::core::detail
