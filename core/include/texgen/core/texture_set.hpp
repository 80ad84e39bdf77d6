#pragma once
/// \file
/// A texture set: colour, height, normal and displacement maps plus a manifest, and the
/// writer that puts it on disk atomically (see shared/design.md for the file formats).

#include <filesystem>
#include <string>

#include <OpenImageIO/imagebuf.h>
#include <nlohmann/json.hpp>

namespace texgen::core {

/// The maps of a texture set, in memory, as float images of equal size.
struct TextureSet {
  std::string name = "texture";  ///< file prefix: <dir>/<name>_basecolor.png etc.
  OIIO::ImageBuf basecolor;      ///< 3 channels, linear RGB in [0,1]
  OIIO::ImageBuf height;         ///< 1 channel, object units along the normal
  OIIO::ImageBuf normal;         ///< 3 channels, unit tangent-space normals (OpenGL: +Y up)
  /// |height| bound in object units: the height PNG stores 0.5 + height / (2 * amplitude).
  float height_amplitude = 1.0f;
  /// Manifest: generator, version, parameters, seed, sizes, colour spaces, timings...
  /// The writer adds file names, colour spaces and the height encoding.
  nlohmann::json manifest = nlohmann::json::object();
};

/// How the files of a set are compressed. Every choice is lossless and standard: the maps
/// decode to the same values whatever the levels, in any PNG or OpenEXR reader.
struct TextureSetWriteOptions {
  /// PNG deflate level, 0..9: 0 stores, 1-3 use ISA-L's igzip (fast), 4-9 zlib (a few
  /// percent smaller, 2-20x slower); see docs/benchmarks.md. Default 2: levels 1-3 cost the
  /// same there, and 2 is within 0.6% of the smallest of them on granite and clouds.
  int png_compression = 2;
  /// OpenEXR compression of the displacement map: "none", "rle", "zips", "zip" or "piz"
  /// (all lossless; float noise compresses by 0-10%, at 1-5x the write time). Default "none".
  std::string exr_compression = "none";
};

/// Throws core::Error naming the option (--png-compression, --exr-compression) and its valid
/// values when `options` are out of range.
void check_write_options(const TextureSetWriteOptions& options);

/// Checks that `name` can prefix the set's files: non-empty, not "." or "..", no '/' or '\\'.
/// Throws core::Error otherwise.
void check_texture_set_name(const std::string& name);

/// Creates `dir` (and its parents) if missing and checks that files can be created in it.
/// write_texture_set does this itself; call it first to fail before long work.
/// Throws core::Error naming the folder and the reason.
void prepare_output_folder(const std::filesystem::path& dir);

/// Writes `<dir>/<name>_basecolor.png` (8-bit sRGB), `_height.png` (16-bit linear,
/// mid-level 0.5), `_normal.png` (8-bit tangent space, OpenGL), `_displacement.exr`
/// (32-bit float, object units) and `<name>.json`. Creates `dir` if needed. All files are
/// written under temporary names and renamed only when every one succeeded, so a failure
/// leaves no partial set. Throws core::Error naming the file and the reason.
/// The manifest gains "files", "color_spaces", "height_encoding", "normal_convention" and
/// "timings_ms"."write_maps", "file_bytes" (each file's size) and "compression". The maps
/// are encoded and written in parallel, in row bands (TBB, in the caller's task arena); the
/// bytes do not depend on the thread count.
void write_texture_set(const TextureSet& set, const std::filesystem::path& dir,
                       const TextureSetWriteOptions& options = {});

class StagedFiles;
/// Writes the set's files (as write_texture_set does) as temporaries of `staged`, to be
/// renamed with other files (a textured mesh, say) by one StagedFiles::commit(). The folder
/// must exist. Throws core::Error naming the file and the reason.
void stage_texture_set(const TextureSet& set, StagedFiles& staged,
                       const TextureSetWriteOptions& options = {});

}  // namespace texgen::core
