#pragma once
/// \file
/// POV-Ray as the peer of `texgen bench render`: finding (or installing) the `povray`
/// executable, writing the comparison scene as a .pov file and timing whole povray runs.

#include <filesystem>
#include <optional>
#include <string>

#include "bench_render_scenes.hpp"

namespace texgen::bench {

/// Whether POV-Ray can be run, and why not.
struct PovrayLocation {
  std::optional<std::filesystem::path> executable;  ///< empty: not available
  std::string note;  ///< how it was found or installed, or why it is missing (and the fix)
};

/// `requested` (a path, or "" to search PATH for `povray`). When the search finds nothing
/// and `allow_install`, runs `apt-get install -y povray` if the process is root and otherwise
/// says how to install it. Never throws for a missing POV-Ray: the note says what happened.
PovrayLocation locate_povray(const std::string& requested, bool allow_install);

/// The comparison scene in POV-Ray 3.7 scene language: the same camera, light, background,
/// ambient and Phong highlight, and a `marble` pigment with turbulence whose veins run along
/// texgen marble's default direction at its frequency, through the same colour ramp
/// (linearised; stops moved so that each colour covers the same share of the phase).
std::string povray_scene_text(const ComparisonScene& scene);

/// What one povray run did.
struct PovrayRun {
  double wall_seconds = 0.0;            ///< fork to exit of the whole process
  std::optional<double> trace_seconds;  ///< POV-Ray's own "Trace Time", from its log
  std::string version;                  ///< e.g. "3.7.0.10.unofficial", from its log
};

/// Runs `executable` on `folder`/scene.pov (written from `scene` beforehand by the caller)
/// with `threads` render threads, no antialiasing, writing `folder`/povray.png (sRGB) and
/// its console output to `folder`/povray.log. Throws core::Error with the log's last line
/// when povray cannot be started or exits non-zero.
PovrayRun run_povray(const std::filesystem::path& executable, const std::filesystem::path& folder,
                     const ComparisonScene& scene, int threads);

}  // namespace texgen::bench
