#pragma once
/// \file
/// The memory estimate of a preview render (texgen preview --max-memory).

#include <cstddef>

namespace texgen::surfaces {

/// Conservative peak bytes of rendering and writing `frames` images of width x height with
/// `aovs` extra float images each, shading a texture set of `set_texels` texels per map (0
/// with --direct) on a mesh of `triangles` faces, program included. Every frame of a
/// turntable is held until the commit. docs/reliability.md compares it with measured peaks.
long double preview_peak_bytes(int width, int height, int frames, int aovs, long double set_texels,
                               std::size_t triangles);

}  // namespace texgen::surfaces
