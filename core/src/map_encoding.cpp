// Encodings of the texture set files (see shared/design.md): exact formulas evaluated per
// pixel here rather than through an OpenColorIO config, so the bytes never depend on the
// machine's colour configuration.

#include "map_encoding.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace texgen::core::detail {

namespace {

float clamp_unit(float value) {
  if (!(value > 0.0f)) {  // also maps NaN to 0
    return 0.0f;
  }
  return std::min(value, 1.0f);
}

/// An image of `source`'s size and channel count, of pixel type `Stored`, holding `encode`
/// of every value.
template <typename Stored, typename Encode>
OIIO::ImageBuf encode_values(const OIIO::ImageBuf& source, Encode encode) {
  OIIO::ImageSpec spec = source.spec();
  spec.set_format(OIIO::BaseTypeFromC<Stored>::value);
  OIIO::ImageBuf encoded(spec);
  const int channels = source.nchannels();
  OIIO::ImageBuf::ConstIterator<float> in(source);
  OIIO::ImageBuf::Iterator<Stored, float> out(encoded);
  for (; !in.done(); ++in, ++out) {
    for (int c = 0; c < channels; ++c) {
      out[c] = encode(in[c]);
    }
  }
  return encoded;
}

}  // namespace

float linear_to_srgb(float linear) {
  const double c = static_cast<double>(clamp_unit(linear));
  const double encoded = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  return clamp_unit(static_cast<float>(encoded));
}

float encode_height(float height, float amplitude) {
  if (amplitude <= 0.0f) {
    return 0.5f;
  }
  return clamp_unit(0.5f + height / (2.0f * amplitude));
}

float encode_normal_component(float component) {
  return clamp_unit(component * 0.5f + 0.5f);
}

OIIO::ImageBuf encode_basecolor(const OIIO::ImageBuf& linear_rgb) {
  return encode_values<std::uint8_t>(linear_rgb, linear_to_srgb);
}

OIIO::ImageBuf encode_height_map(const OIIO::ImageBuf& height, float amplitude) {
  return encode_values<std::uint16_t>(height,
                                      [amplitude](float h) { return encode_height(h, amplitude); });
}

OIIO::ImageBuf encode_normal_map(const OIIO::ImageBuf& normal) {
  return encode_values<std::uint8_t>(normal, encode_normal_component);
}

}  // namespace texgen::core::detail
