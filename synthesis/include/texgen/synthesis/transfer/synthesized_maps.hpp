#pragma once
/// \file
/// Every channel of an exemplar carried through one coordinate map, and the field that
/// shows the result at uv so the tile bake, the atlas bake and the preview use it like any
/// other generator.

#include <memory>
#include <string>

#include <OpenImageIO/imagebuf.h>
#include <nlohmann/json.hpp>

#include "texgen/core/field.hpp"
#include "texgen/synthesis/exemplar/exemplar.hpp"
#include "texgen/synthesis/plane/coordinate_map.hpp"

namespace texgen::synthesis {

/// The synthesised maps, each map.width x map.height.
struct SynthesizedMaps {
  OIIO::ImageBuf color;   ///< 3 channels, the exemplar's encoded (sRGB) values
  OIIO::ImageBuf height;  ///< 1 channel in [0,1], 0.5 = mid level
  OIIO::ImageBuf normal;  ///< 3 channels, unit tangent-space normals; empty = from height
  /// "height map" when the exemplar had one, else "luminance" (height synthesised from the
  /// colour's luminance 0.299 R + 0.587 G + 0.114 B of the encoded values).
  std::string height_source;
};

/// Looks every texel of `map` up in every map of `exemplar`. Throws core::Error when a
/// coordinate lies outside the exemplar.
SynthesizedMaps transfer_maps(const Exemplar& exemplar, const CoordinateMap& map);

/// How the maps lie on a surface.
struct MapPlacement {
  /// Object units per texel of the maps (their width covers width * texel_size in u).
  double texel_size = 1.0 / 256.0;
  /// Height amplitude in texels: height 0..1 spans [-relief, relief] * texel_size. Default 2.
  double relief = 2.0;
};

/// A field showing `maps` periodically at uv (u = 0..1 across the map's width when
/// texel_size * width = 1, v up, row 0 at the top): colour bilinear in linear RGB, height
/// bilinear with its analytic gradient (central differences of the texels, bilinear), or,
/// with a normal map, the gradient the transferred normals encode. At texel centres of a
/// bake of the same size it returns the texels exactly.
std::unique_ptr<core::Field> make_synthesized_field(SynthesizedMaps maps, MapPlacement placement,
                                                    nlohmann::json parameters);

}  // namespace texgen::synthesis
