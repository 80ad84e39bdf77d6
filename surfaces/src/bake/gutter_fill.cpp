#include "bake/gutter_fill.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace texgen::surfaces::detail {

namespace {

/// One pyramid level: per plane its texels, and the shared known flags.
struct Level {
  int width = 0, height = 0;
  std::vector<float*> pixels;  // one per plane
  const std::uint8_t* known = nullptr;
  // Storage for levels above 0 (level 0 is the caller's images).
  std::vector<std::vector<float>> own_pixels;
  std::vector<std::uint8_t> own_known;
};

std::size_t index(int x, int y, int width) {
  return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
         static_cast<std::size_t>(x);
}

template <typename Body>
void for_each_row(int height, const Body& body) {
  tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y) body(y);
  });
}

/// The half-size level above `fine`: each texel the mean of its known children.
Level pull(const Level& fine, std::span<const FillPlane> planes) {
  Level coarse;
  coarse.width = (fine.width + 1) / 2;
  coarse.height = (fine.height + 1) / 2;
  const std::size_t texels =
      static_cast<std::size_t>(coarse.width) * static_cast<std::size_t>(coarse.height);
  for (const FillPlane& plane : planes) {
    coarse.own_pixels.emplace_back(texels * static_cast<std::size_t>(plane.channels), 0.0f);
    coarse.pixels.push_back(coarse.own_pixels.back().data());
  }
  coarse.own_known.assign(texels, 0);
  coarse.known = coarse.own_known.data();
  for_each_row(coarse.height, [&](int y) {
    const int rows = 2 * y + 1 < fine.height ? 2 : 1;
    for (int x = 0; x < coarse.width; ++x) {
      const int columns = 2 * x + 1 < fine.width ? 2 : 1;
      std::size_t children[4];
      int count = 0;
      for (int dy = 0; dy < rows; ++dy) {
        for (int dx = 0; dx < columns; ++dx) {
          const std::size_t child = index(2 * x + dx, 2 * y + dy, fine.width);
          if (fine.known[child] != 0) children[count++] = child;
        }
      }
      if (count == 0) continue;
      const std::size_t texel = index(x, y, coarse.width);
      const float scale = 1.0f / static_cast<float>(count);
      for (std::size_t p = 0; p < planes.size(); ++p) {
        const auto c = static_cast<std::size_t>(planes[p].channels);
        float* out = coarse.pixels[p] + texel * c;
        for (int i = 0; i < count; ++i) {
          const float* in = fine.pixels[p] + children[i] * c;
          for (std::size_t k = 0; k < c; ++k) out[k] += in[k];
        }
        for (std::size_t k = 0; k < c; ++k) out[k] *= scale;
      }
      coarse.own_known[texel] = 1;
    }
  });
  return coarse;
}

/// Where a fine texel centre falls between two coarse texels along one axis: fine texel t
/// is centred at coarse coordinate t / 2 - 0.25, i.e. between (t - 1) >> 1 and the next,
/// with weight 0.75 (t even) or 0.25 (t odd) on the second. Clamped to the level.
struct Tap {
  int first, second;
  float weight;  // of `second`
};
Tap tap(int t, int coarse_size) {
  const int first = (t - 1) >> 1;  // arithmetic shift: -1 for t = 0
  return {std::clamp(first, 0, coarse_size - 1), std::clamp(first + 1, 0, coarse_size - 1),
          (t & 1) == 0 ? 0.75f : 0.25f};
}

/// Fills the unknown texels of `fine` bilinearly from the (complete) level above.
void push(const Level& coarse, const Level& fine, std::span<const FillPlane> planes) {
  std::vector<Tap> column_taps(static_cast<std::size_t>(fine.width));
  for (int x = 0; x < fine.width; ++x)
    column_taps[static_cast<std::size_t>(x)] = tap(x, coarse.width);
  for_each_row(fine.height, [&](int y) {
    const Tap ty = tap(y, coarse.height);
    for (int x = 0; x < fine.width; ++x) {
      const std::size_t texel = index(x, y, fine.width);
      if (fine.known[texel] != 0) continue;
      const Tap& tx = column_taps[static_cast<std::size_t>(x)];
      const std::size_t i00 = index(tx.first, ty.first, coarse.width);
      const std::size_t i10 = index(tx.second, ty.first, coarse.width);
      const std::size_t i01 = index(tx.first, ty.second, coarse.width);
      const std::size_t i11 = index(tx.second, ty.second, coarse.width);
      for (std::size_t p = 0; p < planes.size(); ++p) {
        const auto c = static_cast<std::size_t>(planes[p].channels);
        const float* level = coarse.pixels[p];
        float* out = fine.pixels[p] + texel * c;
        for (std::size_t k = 0; k < c; ++k) {
          const float p00 = level[i00 * c + k], p10 = level[i10 * c + k];
          const float p01 = level[i01 * c + k], p11 = level[i11 * c + k];
          const float top = p00 + (p10 - p00) * tx.weight;
          const float bottom = p01 + (p11 - p01) * tx.weight;
          out[k] = top + (bottom - top) * ty.weight;
        }
      }
    }
  });
}

}  // namespace

bool push_pull_fill(std::span<const FillPlane> planes, int width, int height,
                    std::span<const std::uint8_t> known) {
  if (std::none_of(known.begin(), known.end(), [](std::uint8_t k) { return k != 0; })) {
    return false;
  }
  std::vector<Level> levels(1);
  levels[0].width = width;
  levels[0].height = height;
  levels[0].known = known.data();
  for (const FillPlane& plane : planes) levels[0].pixels.push_back(plane.pixels);
  while (levels.back().width > 1 || levels.back().height > 1) {
    // Moving a Level moves its buffers, so the raw pointers into them stay valid.
    levels.push_back(pull(levels.back(), planes));
  }
  // The 1x1 top is known (some texel is). Each push leaves its level complete.
  for (std::size_t l = levels.size() - 1; l-- > 0;) push(levels[l + 1], levels[l], planes);
  return true;
}

void renormalize_filled(std::span<float> normals, std::span<const std::uint8_t> known) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, known.size()),
                    [&](const tbb::blocked_range<std::size_t>& texels) {
                      for (std::size_t t = texels.begin(); t != texels.end(); ++t) {
                        if (known[t] != 0) continue;
                        float* n = &normals[3 * t];
                        const float length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
                        if (length > 1e-6f && std::isfinite(length)) {
                          for (int k = 0; k < 3; ++k) n[k] /= length;
                        } else {
                          n[0] = 0.0f;
                          n[1] = 0.0f;
                          n[2] = 1.0f;
                        }
                      }
                    });
}

}  // namespace texgen::surfaces::detail
