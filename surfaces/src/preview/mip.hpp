#pragma once
// A MIP pyramid over float texels: 2x2 box filter per level, trilinear lookups with
// wrap-around addressing. uv origin bottom-left (texgen convention), image row 0 on top.

#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace texgen::surfaces::render_detail {

class MipPyramid {
 public:
  /// Copies the first `channels` (1..4) channels of `image` and builds every level down to
  /// 1x1. A level of odd size drops its last row/column when halved.
  MipPyramid(const OIIO::ImageBuf& image, int channels);

  int levels() const { return static_cast<int>(levels_.size()); }
  int channels() const { return channels_; }
  int width(int level = 0) const { return levels_[static_cast<std::size_t>(level)].width; }
  int height(int level = 0) const { return levels_[static_cast<std::size_t>(level)].height; }

  /// How rows are addressed beyond the top and bottom edges: wrap around (tiling textures)
  /// or clamp to the edge row (lat-long maps, whose top and bottom rows are the poles).
  enum class Rows { wrap, clamp };

  /// Bilinear lookup at one level (clamped to the valid range) into out[channels()].
  /// Columns always wrap.
  void bilinear(int level, glm::dvec2 uv, float* out, Rows rows = Rows::wrap) const;

  /// Trilinear lookup: `lod` = log2 of the footprint in level-0 texels (<= 0: level 0,
  /// beyond the last level: the last level).
  void sample(glm::dvec2 uv, double lod, float* out) const;

  /// Channel 0 and its uv derivatives (per uv unit) by central differences over one texel
  /// of the level(s) `lod` selects, blended like sample(): (value, d/du, d/dv).
  glm::dvec3 value_and_gradient(glm::dvec2 uv, double lod) const;

 private:
  struct Level {
    int width = 0;
    int height = 0;
    std::vector<float> texels;
  };
  const float* texel(const Level& level, int x, int y) const;
  glm::dvec3 level_gradient(int level, glm::dvec2 uv) const;

  int channels_ = 0;
  std::vector<Level> levels_;
};

/// Level of detail for a footprint given by the uv derivatives along image x and y:
/// log2 of the longer of the two, in level-0 texels of a `width` x `height` map.
double lod_from_derivatives(glm::dvec2 duv_dx, glm::dvec2 duv_dy, int width, int height);

}  // namespace texgen::surfaces::render_detail
