#pragma once
/// \file
/// texgen against POV-Ray on the same scene (bench_render_scenes.hpp: ComparisonScene), both
/// at kBenchThreads threads, wall clock of everything each needs to go from scene to PNG.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "bench_render_scenes.hpp"
#include "texgen/surfaces/preview/render.hpp"

namespace texgen::bench {

/// How the comparison runs.
struct ComparisonOptions {
  int size = 512;                ///< frame edge in pixels
  int repeats = 3;               ///< timed runs of each renderer (median), after one warm-up
  std::string povray;            ///< povray executable, "" = search PATH
  bool install = true;           ///< install POV-Ray with apt-get when missing and running as root
  std::filesystem::path images;  ///< "" = none; else writes texgen_vs_povray.png there
                                 ///< (texgen left, POV-Ray right)
};

/// Where texgen's time on the comparison scene goes, seconds.
struct TexgenStages {
  double mesh = 0.0;    ///< preview_sphere_mesh_for_view(size): tessellated for the frame
  double bvh = 0.0;     ///< PreviewScene: Embree BVH and per-triangle data
  double field = 0.0;   ///< make_solid("marble")
  double render = 0.0;  ///< render_preview
  double png = 0.0;     ///< write_preview
};

/// The measured figures. povray_* and ratio are empty when POV-Ray is unavailable or fails
/// (povray_note says why); nothing is ever estimated.
struct ComparisonResult {
  int size = 0;
  int threads = 0;
  double texgen_seconds = 0.0;  ///< median: mesh + BVH + field + render + PNG write
  TexgenStages texgen_stages;   ///< each stage's median
  std::size_t texgen_primary_rays = 0;
  std::size_t texgen_shadow_rays = 0;
  std::optional<double> povray_seconds;        ///< median wall time of the povray process
  std::optional<double> povray_trace_seconds;  ///< POV-Ray's own trace time (its log)
  std::optional<double> ratio;                 ///< povray_seconds / texgen_seconds
  std::string povray_version;
  std::string povray_note;
  std::filesystem::path image;  ///< the side-by-side PNG, when written
};

/// texgen's side: builds the preview sphere mesh and its BVH, the default marble field
/// (direct mode: evaluated at the hits, no bake), renders `scene` (1 spp, geometric normals,
/// kBenchThreads workers) and writes it to `png` (empty path = no file). `stages` (may be
/// null) receives the time of each step.
surfaces::PreviewFrame render_comparison_texgen(const ComparisonScene& scene,
                                                const std::filesystem::path& png,
                                                TexgenStages* stages = nullptr);

/// Times both renderers in a scratch folder (removed afterwards), alternating them run by
/// run. `after_run` (may be empty) runs after each timed pair.
ComparisonResult compare_with_povray(const ComparisonOptions& options,
                                     const std::function<void()>& after_run);

}  // namespace texgen::bench
