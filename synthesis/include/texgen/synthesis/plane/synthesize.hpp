#pragma once
/// \file
/// Example-based synthesis in the plane: a periodic (tileable) exemplar-coordinate map of
/// any size grown coarse to fine over a Gaussian stack of the exemplar by discrete texture
/// optimisation (Kwatra et al. 2005, Han et al. 2006): nearest exemplar neighbourhoods found
/// by PatchMatch-style search (propagation, k-coherence candidates, random search) under an
/// occurrence penalty (Kaspar et al. 2015), then each texel takes the vote of the
/// neighbourhoods that cover it. Jitter at every upsampling (Lefebvre & Hoppe 2005) keeps
/// the result from being a collage of large verbatim copies.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "texgen/core/progress.hpp"
#include "texgen/synthesis/exemplar/exemplar.hpp"
#include "texgen/synthesis/plane/coordinate_map.hpp"

namespace texgen::synthesis {

/// Controls of plane synthesis. Defaults suit exemplars of 64..256 texels.
struct PlaneOptions {
  int width = 256;   ///< output width in texels, 1..16384; default 256
  int height = 256;  ///< output height in texels, 1..16384; default 256
  /// Neighbourhood edge in texels, odd, 3..15; default 7 (the quality report's patch).
  int neighbourhood = 7;
  /// Stack levels; 0 = as many as the exemplar holds (the coarsest neighbourhood spans
  /// about half the exemplar's shorter side), at most 8.
  int levels = 0;
  /// Optimisation passes (search + vote) per level; the coarsest level runs twice as many.
  /// 1..32; default 8.
  int iterations = 8;
  /// Jitter when a level is upsampled: blocks of `jitter_block` texels shift by a random
  /// whole offset of up to `jitter` texels of the finer level, 0..8. It breaks
  /// verbatim runs into pieces the next passes stitch; 0 = none (default).
  int jitter = 0;
  /// Edge of a jittered block in texels of the finer level, 1..64; default 8.
  int jitter_block = 8;
  /// Weight of the occurrence penalty: a neighbourhood used twice as often as the average
  /// costs `occurrence_weight` tenths of the exemplar's neighbourhood spread (the mean squared
  /// distance of a neighbourhood to the mean one) more; 0 = off, 0..10; default 1.
  double occurrence_weight = 1.0;
  /// Verbatim regions (output positions whose nearest exemplar neighbourhoods sit at one
  /// constant offset) past this many positions at the finest level cost more to keep or
  /// grow, in proportion to how far past it they are; a quarter of it per coarser level
  /// while that is at least 16. 0 = no limit, 0..1e6; default 240.
  double max_copy_area = 240.0;
  /// Scale of that cost, in neighbourhood spreads, 0..100; default 1.
  double copy_weight = 1.0;
  std::uint64_t seed = 1;  ///< same seed, exemplar and options → the same map, any thread count
};

/// What a run did.
struct PlaneReport {
  int levels = 0;
  std::vector<int> level_width;       ///< output width at each level, finest first
  std::vector<int> level_iterations;  ///< passes run at each level, finest first
  double seconds = 0.0;               ///< wall time of synthesize_plane
  std::vector<std::string> warnings;  ///< e.g. an exemplar barely larger than a neighbourhood
};
void to_json(nlohmann::json& out, const PlaneReport& report);

/// A synthesised map and what it took.
struct PlaneSynthesis {
  CoordinateMap map;
  PlaneReport report;
};

/// Checks the options against the exemplar; throws core::Error naming the option and the
/// valid range (an exemplar smaller than the neighbourhood is refused here).
void check_plane_options(const Exemplar& exemplar, const PlaneOptions& options);

/// Synthesises a periodic coordinate map (its left and right, top and bottom edges meet as
/// in the interior). Uses the caller's TBB arena for threads. `progress` advances by one per
/// pass; its total is plane_passes(exemplar, options).
PlaneSynthesis synthesize_plane(const Exemplar& exemplar, const PlaneOptions& options,
                                core::Progress& progress);

/// Number of passes synthesize_plane will run (for a progress total).
int plane_passes(const Exemplar& exemplar, const PlaneOptions& options);

}  // namespace texgen::synthesis
