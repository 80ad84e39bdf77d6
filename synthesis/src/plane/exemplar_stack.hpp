#pragma once
// The exemplar as a Gaussian stack (Lefebvre & Hoppe 2005): every level keeps the full
// resolution, level l is blurred to the detail a 2^l-coarser output can show, and its
// neighbourhoods sample the exemplar 2^l texels apart. Coordinates stay in exemplar texels.

#include <algorithm>
#include <cstddef>
#include <vector>

#include <glm/vec2.hpp>

#include "texgen/synthesis/exemplar/exemplar.hpp"

namespace texgen::synthesis::plane {

inline constexpr int kFeatureChannels = 3;

/// One stack level and its neighbourhoods. A neighbourhood is `edge` rows of `edge` RGB
/// samples `spacing` texels apart. The rows are not stored per neighbourhood (at the finest
/// level of a 128^2 exemplar that is 10 MB, read at random): `samples` holds the exemplar
/// split by phase (x mod spacing, y mod spacing) so that the samples of one row are
/// contiguous, and a neighbourhood is an offset into it plus `sample_pitch` floats per row.
/// Reads of a row cover `row_reach` floats; those past edge * 3 belong to the next samples
/// and must be masked off.
struct StackLevel {
  int spacing = 1;                        ///< exemplar texels between neighbourhood samples (2^l)
  int width = 0, height = 0;              ///< exemplar size
  int radius = 3;                         ///< neighbourhood half-width in samples
  int margin = 3;                         ///< radius * spacing: first valid centre
  int valid_width = 0, valid_height = 0;  ///< valid centres per row / column
  int row_reach = 0;          ///< floats a read of a row covers: edge * 3 rounded up to 8
  std::vector<float> color;   ///< width * height * 3, this level's blurred exemplar
  std::vector<float> color4;  ///< the same, 4 floats per texel (the fourth is 0)
  /// Per phase, the level's exemplar subsampled by `spacing` with `radius` clamped samples
  /// of border on every side (and row_reach spare floats at the end).
  std::vector<float> samples;
  int sample_pitch = 0;      ///< floats from one row of `samples` to the next
  std::vector<int> rows_at;  ///< offset in `samples` of every neighbourhood's first row
  /// Mean squared distance of a neighbourhood vector to the mean vector: the scale of
  /// match errors at this level.
  float spread = 0.0f;

  std::size_t centre_count() const {
    return static_cast<std::size_t>(valid_width) * static_cast<std::size_t>(valid_height);
  }
  /// Exemplar texel of centre index i.
  glm::ivec2 centre(int i) const { return centres[static_cast<std::size_t>(i)]; }
  std::vector<glm::ivec2> centres;  ///< exemplar texel of every centre index
  /// Centre index of an exemplar texel, clamped into the valid range.
  int index(glm::ivec2 texel) const {
    const int x = std::clamp(texel.x - margin, 0, valid_width - 1);
    const int y = std::clamp(texel.y - margin, 0, valid_height - 1);
    return y * valid_width + x;
  }
  const float* texel_color(glm::ivec2 texel) const {
    return &color[(static_cast<std::size_t>(texel.y) * width + texel.x) * kFeatureChannels];
  }
  const float* texel_color4(glm::ivec2 texel) const {
    return &color4[(static_cast<std::size_t>(texel.y) * width + texel.x) * 4];
  }
  /// First row of neighbourhood i (the next rows follow every sample_pitch floats).
  const float* rows(int i) const {
    return &samples[static_cast<std::size_t>(rows_at[static_cast<std::size_t>(i)])];
  }
};

/// Builds level `level` (0 = finest) for neighbourhoods of edge 2 * radius + 1.
StackLevel build_stack_level(const Exemplar& exemplar, int level, int radius);

/// Most levels whose neighbourhood still spans at most about half the exemplar's shorter
/// side (and at least one).
int max_stack_levels(const Exemplar& exemplar, int radius);

}  // namespace texgen::synthesis::plane
