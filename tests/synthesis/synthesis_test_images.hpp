#pragma once
// Constructed exemplars for the synthesis tests: no shared data needed.

#include <cmath>
#include <cstdint>
#include <vector>

#include <OpenImageIO/imagebuf.h>

#include "texgen/synthesis/exemplar/exemplar.hpp"

namespace texgen::synthesis::testing {

/// A texture of soft random blobs on a darker ground (stationary, structured), values
/// quantised to 8 bits as a PNG exemplar would be.
inline Exemplar blob_exemplar(int width, int height, std::uint32_t seed = 7) {
  std::vector<float> pixels(static_cast<std::size_t>(width) * height * 3, 0.2f);
  std::uint32_t state = seed;
  const auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return static_cast<float>(state >> 8) / 16777216.0f;
  };
  const int blobs = width * height / 60;
  for (int b = 0; b < blobs; ++b) {
    const float cx = next() * static_cast<float>(width), cy = next() * static_cast<float>(height),
                radius = 1.5f + 2.5f * next();
    const float tone[3] = {0.5f + 0.5f * next(), 0.4f + 0.3f * next(), 0.2f * next()};
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const float d = std::hypot(static_cast<float>(x) - cx, static_cast<float>(y) - cy);
        if (d < radius) {
          for (int c = 0; c < 3; ++c)
            pixels[(static_cast<std::size_t>(y) * width + x) * 3 + c] = tone[c];
        }
      }
  }
  for (float& v : pixels) v = std::round(v * 255.0f) / 255.0f;
  OIIO::ImageBuf image(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT));
  image.set_pixels(image.roi(), OIIO::TypeDesc::FLOAT, pixels.data());
  return make_exemplar(image, "blobs");
}

}  // namespace texgen::synthesis::testing
