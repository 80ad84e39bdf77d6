// Encodings of the texture set files (see shared/design.md): exact formulas evaluated per
// value here rather than through an OpenColorIO config, so the bytes never depend on the
// machine's colour configuration. sRGB goes through a table built from the exact formula.

#include "map_encoding.hpp"

#include <algorithm>
#include <array>
#include <bit>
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

/// The 8-bit sRGB code of a linear value as a step function: thresholds[k] is the smallest
/// float in [0,1] whose code is >= k, and start[b] the code of the smallest float in bucket
/// b (the float's bits >> kBucketShift). A code is found from its bucket's start by at most
/// a few threshold comparisons, since the function only rises.
class SrgbTable {
 public:
  static constexpr int kBucketShift = 15;
  static constexpr std::uint32_t kOneBits = 0x3f800000u;  // 1.0f

  SrgbTable() {
    thresholds_[0] = 0.0f;
    for (int code = 1; code < 256; ++code) {
      // Smallest bit pattern in [0, 1.0f] with reference code >= `code` (codes only rise).
      std::uint32_t low = 0, high = kOneBits;
      while (low < high) {
        const std::uint32_t mid = low + (high - low) / 2;
        if (reference(std::bit_cast<float>(mid)) >= code) {
          high = mid;
        } else {
          low = mid + 1;
        }
      }
      thresholds_[static_cast<std::size_t>(code)] = std::bit_cast<float>(low);
    }
    thresholds_[256] = 2.0f;  // above every clamped input: ends the search
    for (std::size_t b = 0; b < start_.size(); ++b) {
      const auto bits = static_cast<std::uint32_t>(b << kBucketShift);
      start_[b] = static_cast<std::uint8_t>(reference(std::bit_cast<float>(bits)));
    }
  }

  std::uint8_t code(float linear) const {
    if (!(linear > 0.0f)) return 0;  // negative, zero, NaN
    if (linear >= 1.0f) return 255;
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(linear);
    auto code = static_cast<std::size_t>(start_[bits >> kBucketShift]);
    while (linear >= thresholds_[code + 1]) ++code;
    return static_cast<std::uint8_t>(code);
  }

 private:
  static int reference(float linear) { return quantize8(linear_to_srgb(linear)); }

  std::array<float, 257> thresholds_{};
  std::array<std::uint8_t, (kOneBits >> kBucketShift) + 1> start_{};
};

const SrgbTable& srgb_table() {
  static const SrgbTable table;
  return table;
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

std::uint8_t quantize8(float value) {
  const float scaled = std::clamp(value * 255.0f + 0.5f, 0.0f, 255.0f);
  return static_cast<std::uint8_t>(scaled);
}

std::uint16_t quantize16(float value) {
  const float scaled = std::clamp(value * 65535.0f + 0.5f, 0.0f, 65535.0f);
  return static_cast<std::uint16_t>(scaled);
}

std::uint8_t srgb8(float linear) {
  return srgb_table().code(linear);
}

void encode_basecolor_values(const float* linear, std::uint8_t* out, int count) {
  const SrgbTable& table = srgb_table();
  for (int i = 0; i < count; ++i) out[i] = table.code(linear[i]);
}

void encode_height_values(const float* height, float amplitude, std::uint8_t* out, int count) {
  for (int i = 0; i < count; ++i) {
    const std::uint16_t value = quantize16(encode_height(height[i], amplitude));
    out[2 * i] = static_cast<std::uint8_t>(value >> 8);
    out[2 * i + 1] = static_cast<std::uint8_t>(value & 0xffu);
  }
}

void encode_normal_values(const float* normal, std::uint8_t* out, int count) {
  // quantize8(encode_normal_component(n)) in a form the compiler vectorises: the clamped
  // value v in [0,1] gives v * 255 + 0.5 in [0.5, 255.5], whose truncation needs no clamp.
  for (int i = 0; i < count; ++i) {
    float v = normal[i] * 0.5f + 0.5f;
    v = v > 0.0f ? v : 0.0f;  // NaN -> 0
    v = v < 1.0f ? v : 1.0f;
    out[i] = static_cast<std::uint8_t>(static_cast<int>(v * 255.0f + 0.5f));
  }
}

}  // namespace texgen::core::detail
