#pragma once
/// \file
/// Writing preview frames: PNG (8-bit, sRGB-encoded) or EXR (32-bit float, linear) chosen
/// by the file extension, AOVs as `<stem>_<aov>.exr` beside it, every file through
/// core::StagedFiles so that a failure leaves no half-written image.

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "texgen/core/staged_files.hpp"
#include "texgen/surfaces/preview/render.hpp"

namespace texgen::surfaces {

/// Throws core::Error unless `path` ends in .png or .exr (case-insensitive).
void check_preview_path(const std::filesystem::path& path);

/// The file names `path` and `frame`'s AOVs will get: path itself, then
/// `<stem>_normal.exr`, `_uv.exr`, `_depth.exr`, `_albedo.exr` for the AOVs present.
std::vector<std::filesystem::path> preview_file_paths(const std::filesystem::path& path,
                                                      const PreviewFrame& frame);

/// Writes `frame` (and its AOVs) as temporaries of `staged` (whose folder is path's);
/// `staged.commit()` puts them in place. Throws core::Error naming the file.
void stage_preview(const PreviewFrame& frame, const std::filesystem::path& path,
                   core::StagedFiles& staged);

/// stage_preview + commit in path's folder (which must exist).
void write_preview(const PreviewFrame& frame, const std::filesystem::path& path);

/// The colour images side by side, left to right, on one row (equal heights required;
/// throws core::Error otherwise). Stats are summed. AOVs are dropped.
PreviewFrame side_by_side(std::span<const PreviewFrame> frames);

}  // namespace texgen::surfaces
