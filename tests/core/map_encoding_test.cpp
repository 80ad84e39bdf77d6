// The map encodings against OpenImageIO's float-to-integer conversion and the exact sRGB
// formula: the table and the vectorised loops give the bytes the old per-pixel path gave.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <OpenImageIO/fmath.h>

#include "map_encoding.hpp"

namespace texgen::core::detail {
namespace {

/// What the writer stored before the table: OIIO's conversion of the exact sRGB value.
std::uint8_t reference_srgb8(float linear) {
  return OIIO::convert_type<float, std::uint8_t>(linear_to_srgb(linear));
}

TEST(MapEncoding, QuantizersEqualOpenImageIOsConversion) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<float> values{0.0f, 1.0f, 0.5f, 1.0f / 255.0f, 0.5f / 255.0f, 0.5f / 65535.0f};
  for (int i = 0; i < 200000; ++i) values.push_back(unit(random));
  for (int k = 0; k < 256; ++k) {  // around every rounding boundary
    const float edge = (static_cast<float>(k) + 0.5f) / 255.0f;
    values.push_back(std::nextafter(edge, 0.0f));
    values.push_back(edge);
    values.push_back(std::nextafter(edge, 1.0f));
  }
  for (const float v : values) {
    ASSERT_EQ(quantize8(v), (OIIO::convert_type<float, std::uint8_t>(v))) << v;
    ASSERT_EQ(quantize16(v), (OIIO::convert_type<float, std::uint16_t>(v))) << v;
  }
}

TEST(MapEncoding, SrgbTableEqualsTheFormulaEverywhere) {
  // The code only rises with the input, so equality at both sides of every step, at the
  // ends and on random inputs shows equality on all floats.
  int steps = 0;
  std::uint8_t previous = 0;
  for (std::uint32_t bits = 0; bits <= 0x3f800000u; bits += 4099u) {
    const float v = std::bit_cast<float>(bits);
    ASSERT_EQ(srgb8(v), reference_srgb8(v)) << v;
  }
  for (int code = 1; code < 256; ++code) {
    // The smallest float with this code, by bisection on the reference.
    std::uint32_t low = 0, high = 0x3f800000u;
    while (low < high) {
      const std::uint32_t mid = low + (high - low) / 2;
      if (reference_srgb8(std::bit_cast<float>(mid)) >= code) {
        high = mid;
      } else {
        low = mid + 1;
      }
    }
    const float edge = std::bit_cast<float>(low);
    const float below = std::bit_cast<float>(low - 1);
    ASSERT_EQ(srgb8(edge), reference_srgb8(edge)) << code;
    ASSERT_EQ(srgb8(below), reference_srgb8(below)) << code;
    ASSERT_GE(reference_srgb8(edge), previous);
    previous = reference_srgb8(edge);
    ++steps;
  }
  EXPECT_EQ(steps, 255);
  for (const float v :
       {-1.0f, -0.0f, 0.0f, 1.0f, 2.0f, std::numeric_limits<float>::infinity(),
        -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN(),
        std::numeric_limits<float>::denorm_min()}) {
    EXPECT_EQ(srgb8(v), reference_srgb8(v)) << v;
  }
}

TEST(MapEncoding, RowEncodersEqualTheScalarFormulas) {
  std::mt19937 random(11);
  std::uniform_real_distribution<float> wide(-1.5f, 1.5f);
  std::vector<float> values(4099);
  for (float& v : values) v = wide(random);
  values[0] = std::numeric_limits<float>::quiet_NaN();
  values[1] = std::numeric_limits<float>::infinity();
  values[2] = -std::numeric_limits<float>::infinity();
  const int n = static_cast<int>(values.size());
  std::vector<std::uint8_t> color(values.size()), normal(values.size()), height(2 * values.size());
  encode_basecolor_values(values.data(), color.data(), n);
  encode_normal_values(values.data(), normal.data(), n);
  encode_height_values(values.data(), 0.75f, height.data(), n);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const float v = values[i];
    ASSERT_EQ(color[i], reference_srgb8(v)) << v;
    ASSERT_EQ(normal[i], (OIIO::convert_type<float, std::uint8_t>(encode_normal_component(v))))
        << v;
    const std::uint16_t h = OIIO::convert_type<float, std::uint16_t>(encode_height(v, 0.75f));
    ASSERT_EQ(height[2 * i], h >> 8) << v;
    ASSERT_EQ(height[2 * i + 1], h & 0xff) << v;
  }
}

}  // namespace
}  // namespace texgen::core::detail
