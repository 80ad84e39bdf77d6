#pragma once
/// \file
/// Assembling tile sets (each written with `--region`, e.g. by the jobs `texgen solid
/// --tiles N --emit-jobs F` writes) into the one set the whole image would have been.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace texgen::core {

/// What a stitch wrote.
struct StitchedSet {
  std::string name;                     ///< the set's file prefix, as in the tiles
  int size = 0;                         ///< edge of the full image in pixels
  int tiles = 0;                        ///< tile sets assembled
  std::filesystem::path manifest_path;  ///< <output>/<name>.json
};

/// Reads the tile sets in the immediate subfolders of `tiles_folder` (one texture-set
/// manifest with a "region" per folder) and writes, into `output_folder`, the full set: each
/// map's pixels copied as stored (8/16-bit PNG, float EXR), streamed row by row with the
/// writer's file settings, so the maps equal the whole image's byte for byte, and the
/// tiles' manifest with the full region, "stitched_from" and `manifest_additions` merged in.
/// Memory: a few rows per map, whatever the image size. Everything is checked before
/// anything is written: the tiles must agree on everything but their region (generator,
/// parameters, seed, size ...), cover the image exactly once, and hold every map at their
/// region's size. Files land atomically (StagedFiles). Throws core::Error naming the tile,
/// file or pixel and what would be right.
StitchedSet stitch_texture_set(const std::filesystem::path& tiles_folder,
                               const std::filesystem::path& output_folder,
                               const nlohmann::json& manifest_additions);

}  // namespace texgen::core
