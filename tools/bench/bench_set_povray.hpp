#pragma once
/// \file
/// POV-Ray as the peer of `bench set`: the granite tile as a POV-Ray scene, rendered to one
/// PNG of the same size.

#include <filesystem>
#include <string>

namespace texgen::bench {

/// A .pov scene whose every pixel is POV-Ray's granite pigment on the unit tile [0,1]^2
/// (orthographic camera, emission only, no lights): texgen granite's defaults (frequency 20,
/// 6 octaves) and colour ramp, the ramp's sRGB colours made linear for assumed_gamma 1.
std::string povray_granite_scene();

/// Renders povray_granite_scene() as a `size` x `size` PNG (sRGB, no antialiasing) in
/// `folder` on `threads` threads and returns the wall seconds of the whole povray process.
/// Throws core::Error when povray fails.
double time_povray_granite(const std::filesystem::path& povray, const std::filesystem::path& folder,
                           int size, int threads);

}  // namespace texgen::bench
