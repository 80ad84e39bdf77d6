#include <vector>

#include "texgen/core/error.hpp"
#include "texgen/synthesis/transfer/synthesized_maps.hpp"

namespace texgen::synthesis {
namespace {

/// `source` looked up through `map`, `channels` float channels.
OIIO::ImageBuf lookup(const OIIO::ImageBuf& source, const CoordinateMap& map, int channels) {
  const int sw = source.spec().width;
  std::vector<float> pixels(static_cast<std::size_t>(source.spec().width) * source.spec().height *
                            channels);
  source.get_pixels(source.roi(), OIIO::TypeDesc::FLOAT, pixels.data());
  OIIO::ImageBuf out(OIIO::ImageSpec(map.width, map.height, channels, OIIO::TypeDesc::FLOAT));
  std::vector<float> result(static_cast<std::size_t>(map.width) * map.height * channels);
  for (std::size_t i = 0; i < map.texel.size(); ++i) {
    const glm::ivec2 t = map.texel[i];
    const float* src = &pixels[(static_cast<std::size_t>(t.y) * sw + t.x) * channels];
    for (int c = 0; c < channels; ++c) result[i * channels + c] = src[c];
  }
  out.set_pixels(out.roi(), OIIO::TypeDesc::FLOAT, result.data());
  return out;
}

}  // namespace

SynthesizedMaps transfer_maps(const Exemplar& exemplar, const CoordinateMap& map) {
  for (const glm::ivec2 t : map.texel) {
    if (t.x < 0 || t.y < 0 || t.x >= exemplar.width() || t.y >= exemplar.height_px()) {
      throw core::Error("coordinate map", "a texel points outside the exemplar");
    }
  }
  SynthesizedMaps maps;
  maps.color = lookup(exemplar.color, map, 3);
  if (exemplar.has_height()) {
    maps.height = lookup(exemplar.height, map, 1);
    maps.height_source = "height map";
  } else {
    std::vector<float> rgb(map.texel.size() * 3), grey(map.texel.size());
    maps.color.get_pixels(maps.color.roi(), OIIO::TypeDesc::FLOAT, rgb.data());
    for (std::size_t i = 0; i < grey.size(); ++i)
      grey[i] = 0.299f * rgb[3 * i] + 0.587f * rgb[3 * i + 1] + 0.114f * rgb[3 * i + 2];
    maps.height = OIIO::ImageBuf(OIIO::ImageSpec(map.width, map.height, 1, OIIO::TypeDesc::FLOAT));
    maps.height.set_pixels(maps.height.roi(), OIIO::TypeDesc::FLOAT, grey.data());
    maps.height_source = "luminance";
  }
  if (exemplar.has_normal()) maps.normal = lookup(exemplar.normal, map, 3);
  return maps;
}

}  // namespace texgen::synthesis
