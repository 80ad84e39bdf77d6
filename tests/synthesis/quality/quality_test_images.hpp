#pragma once
/// \file
/// Images the quality tests are built from: 8-bit values (n / 255) as PNG files give, in
/// float ImageBufs.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>

namespace texgen::synthesis::testing {

inline OIIO::ImageBuf blank(int w, int h, int channels = 3) {
  return OIIO::ImageBuf(OIIO::ImageSpec(w, h, channels, OIIO::TypeDesc::FLOAT));
}

inline float value(const OIIO::ImageBuf& image, int x, int y, int c) {
  return image.getchannel(x, y, 0, c);
}

inline void set(OIIO::ImageBuf& image, int x, int y, const float* v) {
  image.setpixel(x, y, v);
}

/// Independent uniform 8-bit values in every channel (white noise).
inline OIIO::ImageBuf white_noise(int w, int h, unsigned seed, int channels = 3) {
  std::mt19937 rng(seed);
  OIIO::ImageBuf image = blank(w, h, channels);
  std::vector<float> v(static_cast<size_t>(channels));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (float& c : v) c = static_cast<float>(rng() % 256) / 255.0f;
      set(image, x, y, v.data());
    }
  }
  return image;
}

/// Every channel `n / 255`.
inline OIIO::ImageBuf constant(int w, int h, int n) {
  OIIO::ImageBuf image = blank(w, h);
  const float v[3] = {static_cast<float>(n) / 255.0f, static_cast<float>(n) / 255.0f,
                      static_cast<float>(n) / 255.0f};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) set(image, x, y, v);
  }
  return image;
}

/// `tile` repeated periodically over w x h.
inline OIIO::ImageBuf tiling(const OIIO::ImageBuf& tile, int w, int h) {
  const int tw = tile.spec().width, th = tile.spec().height;
  OIIO::ImageBuf image = blank(w, h);
  float v[3];
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      tile.getpixel(x % tw, y % th, v, 3);
      set(image, x, y, v);
    }
  }
  return image;
}

/// The w x h window of `image` whose top-left pixel is (x0, y0).
inline OIIO::ImageBuf crop(const OIIO::ImageBuf& image, int x0, int y0, int w, int h) {
  OIIO::ImageBuf out = blank(w, h);
  float v[3];
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      image.getpixel(x0 + x, y0 + y, v, 3);
      set(out, x, y, v);
    }
  }
  return out;
}

/// A w x h mosaic of `block` x `block` squares copied from random places of `source`
/// (3 channels), with an optional uniform perturbation of up to +-`noise` / 255 (the values
/// then quantised to 8 bits and clamped to [0,1]).
inline OIIO::ImageBuf mosaic(const OIIO::ImageBuf& source, int w, int h, int block, unsigned seed,
                             int noise = 0) {
  std::mt19937 rng(seed);
  const int sw = source.spec().width, sh = source.spec().height;
  OIIO::ImageBuf out = blank(w, h);
  float v[3];
  for (int by = 0; by < h; by += block) {
    for (int bx = 0; bx < w; bx += block) {
      const int sx = static_cast<int>(rng() % static_cast<unsigned>(sw - block + 1));
      const int sy = static_cast<int>(rng() % static_cast<unsigned>(sh - block + 1));
      for (int y = by; y < std::min(h, by + block); ++y) {
        for (int x = bx; x < std::min(w, bx + block); ++x) {
          source.getpixel(sx + x - bx, sy + y - by, v, 3);
          for (float& c : v) {
            if (noise == 0) continue;
            const int n = static_cast<int>(std::lround(c * 255.0f)) +
                          static_cast<int>(rng() % static_cast<unsigned>(2 * noise + 1)) - noise;
            c = static_cast<float>(std::clamp(n, 0, 255)) / 255.0f;
          }
          set(out, x, y, v);
        }
      }
    }
  }
  return out;
}

/// Writes the first three channels as binary PPM (P6, 8 bits: lround(255 v)).
inline bool write_ppm(const OIIO::ImageBuf& image, const std::filesystem::path& path) {
  const int w = image.spec().width, h = image.spec().height;
  std::ofstream out(path, std::ios::binary);
  out << "P6\n" << w << " " << h << "\n255\n";
  float v[3];
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      image.getpixel(x, y, v, 3);
      for (const float c : v) {
        out.put(static_cast<char>(static_cast<unsigned char>(
            std::clamp(static_cast<int>(std::lround(c * 255.0f)), 0, 255))));
      }
    }
  }
  return static_cast<bool>(out);
}

}  // namespace texgen::synthesis::testing
