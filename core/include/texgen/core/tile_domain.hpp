#pragma once
/// \file
/// The 2D tile domain: evaluates a field over a square image lying in the plane z = `z`,
/// covering [0, extent)^2 in object units, and produces a texture set.

#include <cstdint>

#include "texgen/core/field.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/core/texture_set.hpp"

namespace texgen::core {

/// A sub-rectangle of the full image, in pixels, origin top-left.
struct PixelRegion {
  int x = 0, y = 0, width = 0, height = 0;
};

/// Where and how finely a tile is sampled.
struct TileDomain {
  int size = 1024;      ///< full image edge in pixels, 1..32768; default 1024
  double extent = 1.0;  ///< edge of the tile in object units, > 0; default 1
  double z = 0.0;       ///< plane the tile lies in, object units; default 0
  /// Rendered part of the image; width/height 0 = the whole image. Pixel (i, j) of the
  /// full image is the sample at u = (i + 0.5) / size, v = 1 - (j + 0.5) / size, so any
  /// region equals the same crop of the full image bit for bit.
  PixelRegion region{};
};

/// Evaluates `field` at every texel of `domain.region` (footprint = extent / size) with
/// `threads` worker threads (0 = all cores) and returns the maps. The normal map comes
/// from the field's analytic height gradient (central differences over half a texel when
/// the field has none). Deterministic whatever the thread count or region split.
/// `progress` advances by one unit per rendered row: give it a total of the region height.
/// The manifest holds generator, parameters, size, region, extent, z and timings_ms.bake.
/// Throws core::Error for a size outside 1..32768, an extent <= 0, a region outside the
/// image, threads < 0 or maps larger than the machine's memory.
TextureSet bake_tile(const Field& field, const TileDomain& domain, int threads, Progress& progress);

class TextureSetStream;

/// Bakes as bake_tile does, band by band straight into `stream` (made for the region's size
/// and field.height_amplitude()), so the float maps are never whole in memory: each band is
/// baked, encoded and compressed by one worker while others bake and write other bands,
/// with `threads` worker threads (0 = all cores). The files equal write_texture_set of
/// bake_tile's set, byte for byte. Returns the manifest bake_tile's set would hold, its
/// timings_ms being "bake_and_write" (wall) and "bake" (baking alone, milliseconds summed
/// over the workers: it overlaps the writing).
/// Call stream.finish() with it. Throws as bake_tile does, or when the sizes differ.
nlohmann::json bake_tile_into(const Field& field, const TileDomain& domain, int threads,
                              Progress& progress, TextureSetStream& stream);

}  // namespace texgen::core
