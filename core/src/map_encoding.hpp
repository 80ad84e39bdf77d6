#pragma once
// How the in-memory maps of a texture set become the values stored in its files, row by row.

#include <cstdint>

namespace texgen::core::detail {

/// sRGB transfer function (IEC 61966-2-1) of a linear value, clamped to [0,1]; NaN -> 0.
/// The reference the 8-bit table below reproduces exactly.
float linear_to_srgb(float linear);

/// Height map value: 0.5 + height / (2 * amplitude), clamped to [0,1]; 0.5 when amplitude is 0.
float encode_height(float height, float amplitude);

/// Normal map value of one component in [-1,1]: n * 0.5 + 0.5, clamped to [0,1].
float encode_normal_component(float component);

/// `value` in [0,1] to 0..255 the way OpenImageIO converts float to uint8:
/// truncation of value * 255 + 0.5 in float arithmetic.
std::uint8_t quantize8(float value);

/// `value` in [0,1] to 0..65535 the way OpenImageIO converts float to uint16.
std::uint16_t quantize16(float value);

/// quantize8(linear_to_srgb(linear)) for any float, by table lookup (no pow): equal for every
/// input, NaN and infinities included.
std::uint8_t srgb8(float linear);

/// `count` linear RGB floats to 8-bit sRGB bytes.
void encode_basecolor_values(const float* linear, std::uint8_t* out, int count);

/// `count` heights (object units) to 16-bit big-endian encode_height values (PNG's order).
void encode_height_values(const float* height, float amplitude, std::uint8_t* out, int count);

/// `count` normal components to 8-bit encode_normal_component values.
void encode_normal_values(const float* normal, std::uint8_t* out, int count);

}  // namespace texgen::core::detail
