#pragma once
/// \file
/// Throughput of texgen's noise (batch and single-point APIs) and of libnoise on the same
/// points. All workloads are timed round-robin (see interleaved_median_seconds), so the
/// ratios between them hold even when the machine's load drifts.

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "texgen/procedural/noise.hpp"
#include "texture_grid.hpp"

namespace texgen::bench {

/// How the throughput measurements are run.
struct ThroughputSetup {
  int repeats = 7;                ///< timed rounds (median); >= 1
  std::size_t batch_size = 4096;  ///< points per batch-API call; >= 1
  /// Walks of the grid per timed round of each batch workload (>= 1): a round of 1M points
  /// takes ~2 ms on 2 threads, against ~0.1-0.2 ms for the arena to wake its worker, which a
  /// single walk would charge to the speed-up.
  int batch_passes = 4;
};

/// Medians, in millions of samples per second unless stated.
struct ThroughputResult {
  double batch_1t = 0.0;  ///< batch API, value only, all octaves, 1 thread
  double batch_2t = 0.0;  ///< the same, parallel over batches in a 2-thread task arena
  /// Batch API, 1 thread: (value + gradient time) / (value-only time).
  double gradient_cost_ratio = 0.0;
  double single_point_1t = 0.0;       ///< `evaluate(spec, position, 0)` in a loop, 1 thread
  std::optional<double> libnoise_1t;  ///< empty when built without libnoise
};

/// Batch API (value, 1 thread) and libnoise on one set of points, medians in Msamples/s.
struct PointSetThroughput {
  double batch_1t = 0.0;
  std::optional<double> libnoise_1t;  ///< empty when built without libnoise
};

/// The benchmark's noise: 3D improved gradient fBm, 4 octaves, first-octave frequency 8
/// (cycles per unit), lacunarity 2, gain 0.5, seed 0.
procedural::NoiseSpec fbm4_spec();

/// Measures every figure of ThroughputResult for `spec` on `grid`. `after_round` (may be
/// empty) runs after each timed round.
ThroughputResult measure_throughput(const procedural::NoiseSpec& spec, const TextureGrid& grid,
                                    const ThroughputSetup& setup,
                                    const std::function<void()>& after_round);

/// The batch API and libnoise on each of `sets` (by pointer, none null), all timed
/// round-robin in one set of rounds; one result per set, in order.
std::vector<PointSetThroughput> measure_point_sets(const procedural::NoiseSpec& spec,
                                                   const std::vector<const TextureGrid*>& sets,
                                                   const ThroughputSetup& setup,
                                                   const std::function<void()>& after_round);

/// The libnoise workload: GradientCoherentNoise3D (QUALITY_STD, as its Perlin module uses)
/// summed over the spec's octaves by hand at every grid point, results into `out` (resized
/// to the grid). Empty function when built without libnoise.
std::function<void()> libnoise_workload(const procedural::NoiseSpec& spec, const TextureGrid& grid,
                                        std::vector<float>& out);

}  // namespace texgen::bench
