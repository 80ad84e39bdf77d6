#pragma once
/// \file
/// Reading a texture set back from disk (the inverse of write_texture_set): the manifest
/// `<dir>/<name>.json` and the maps it lists, decoded to the in-memory conventions of
/// core::TextureSet (linear colour, height in object units, unit normals).

#include <filesystem>
#include <string>

#include "texgen/core/texture_set.hpp"

namespace texgen::core {

/// Finds the manifest of a texture set. `location` is a manifest file (`*.json`) or a
/// folder; in a folder, `name` (the set's file prefix) picks `<name>.json`, and when `name`
/// is empty the folder must hold exactly one manifest (a `*.json` with a "files" object).
/// Throws core::Error for a missing path, no manifest, several manifests without a name
/// (listing them) or a named manifest that does not exist.
std::filesystem::path find_texture_set_manifest(const std::filesystem::path& location,
                                                const std::string& name = "");

/// Reads the texture set found by find_texture_set_manifest(location, name):
/// - basecolor: 3 channels (a 4th, alpha, is ignored), decoded from sRGB to linear unless
///   the manifest's "color_spaces"."basecolor" says "linear";
/// - height: 1 channel, decoded as (value - mid_level) * scale with manifest
///   "height_encoding" {"mid_level", "scale", "amplitude"} (defaults 0.5, 2 * amplitude, 0.5);
/// - normal: 3 channels, value * 2 - 1, renormalised (a zero vector becomes +Z);
/// - displacement (optional entry): its header must exist with 1 channel and the same size.
/// The result's manifest is the file's; name is the manifest's stem; height_amplitude comes
/// from "height_encoding"."amplitude" (else scale / 2).
/// Throws core::Error naming the file and what is wrong: unreadable or malformed manifest,
/// a missing "files" entry or file, a file name leading outside the manifest's folder
/// (absolute or up with `..`), wrong channel counts, maps of different sizes, a map whose
/// header declares more pixels than this machine's memory holds (checked before decoding).
TextureSet read_texture_set(const std::filesystem::path& location, const std::string& name = "");

}  // namespace texgen::core
