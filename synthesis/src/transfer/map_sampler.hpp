#pragma once
// Internal: synthesised (or exemplar) maps decoded once for fields — colour in linear RGB,
// height in object units, slopes from the normal map or the height's central differences —
// and sampled bilinearly at continuous texel positions, wrapping (a periodic tile) or
// clamped at the edges (an exemplar).

#include <cstddef>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "texgen/synthesis/transfer/synthesized_maps.hpp"

namespace texgen::synthesis::detail {

enum class MapEdges { wrap, clamp };

/// What the maps say at one position.
struct MapValue {
  glm::vec3 color{0.0f};  ///< linear RGB
  float height = 0.0f;    ///< object units
  /// Height slope (object units per object unit) along the maps' +x (columns) and up
  /// (against the rows).
  glm::vec2 slope{0.0f};
};

class MapSampler {
 public:
  MapSampler(const SynthesizedMaps& maps, MapPlacement placement, MapEdges edges);

  /// Bilinear at column `x`, row `y` (texel centres at whole numbers).
  MapValue at(double x, double y) const;
  /// |height| bound: relief * texel_size.
  float amplitude() const { return amplitude_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  std::size_t index(int x, int y) const;

  int width_, height_;
  MapEdges edges_;
  std::vector<float> color_, height_map_, slope_;
  float amplitude_ = 0.0f;
};

}  // namespace texgen::synthesis::detail
