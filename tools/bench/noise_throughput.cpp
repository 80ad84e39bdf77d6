#include "noise_throughput.hpp"

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <glm/vec4.hpp>

#include "bench_timing.hpp"

namespace texgen::bench {
namespace {

namespace tp = texgen::procedural;

/// Output buffers for the whole grid, so every batch writes its own slice (no sharing
/// between threads) and nothing is dead.
struct Outputs {
  explicit Outputs(std::size_t count, bool with_gradient) : value(count) {
    if (with_gradient) {
      for (auto& axis : gradient) axis.resize(count);
    }
  }
  std::vector<float> value;
  std::array<std::vector<float>, 3> gradient;
};

/// Evaluates batch `b` of the grid into `out` (gradients too when `out` has them).
void evaluate_batch(const tp::NoiseSpec& spec, const TextureGrid& grid, std::size_t batch_size,
                    std::size_t b, Outputs& out) {
  const std::size_t begin = b * batch_size;
  const std::size_t count = std::min(batch_size, grid.size() - begin);
  tp::PointBatch points;
  points.count = count;
  points.x = grid.x.data() + begin;
  points.y = grid.y.data() + begin;
  points.z = grid.z.data() + begin;
  tp::SampleBatch samples;
  samples.value = out.value.data() + begin;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    if (!out.gradient[axis].empty()) samples.gradient[axis] = out.gradient[axis].data() + begin;
  }
  tp::evaluate(spec, points, samples);
}

/// Every batch of the grid in order, on the calling thread, `passes` times.
std::function<void()> serial_batches(const tp::NoiseSpec& spec, const TextureGrid& grid,
                                     std::size_t batch_size, int passes, Outputs& out) {
  return [&spec, &grid, batch_size, passes, &out] {
    const std::size_t batches = (grid.size() + batch_size - 1) / batch_size;
    for (int pass = 0; pass < passes; ++pass) {
      for (std::size_t b = 0; b < batches; ++b) evaluate_batch(spec, grid, batch_size, b, out);
      do_not_optimize(out.value.data());
    }
  };
}

/// Every batch of the grid, spread over the threads of `arena`, `passes` times in one
/// `execute` (the worker stays awake between passes).
std::function<void()> parallel_batches(const tp::NoiseSpec& spec, const TextureGrid& grid,
                                       std::size_t batch_size, int passes, Outputs& out,
                                       tbb::task_arena& arena) {
  return [&spec, &grid, batch_size, passes, &out, &arena] {
    const std::size_t batches = (grid.size() + batch_size - 1) / batch_size;
    arena.execute([&] {
      for (int pass = 0; pass < passes; ++pass) {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, batches),
                          [&](const tbb::blocked_range<std::size_t>& range) {
                            for (std::size_t b = range.begin(); b < range.end(); ++b) {
                              evaluate_batch(spec, grid, batch_size, b, out);
                            }
                          });
      }
    });
    do_not_optimize(out.value.data());
  };
}

/// The single-point API at every grid point, through a noise planned once (as a caller
/// evaluating point by point would use it).
std::function<void()> single_points(const tp::NoiseSpec& spec, const TextureGrid& grid,
                                    std::vector<float>& out) {
  return [noise = tp::Noise(spec), &grid, &out] {
    for (std::size_t i = 0; i < grid.size(); ++i) {
      const glm::dvec4 position(grid.x[i], grid.y[i], grid.z[i], 0.0);
      out[i] = noise.evaluate(position, 0.0f).value;
    }
    do_not_optimize(out.data());
  };
}

double msps(std::size_t samples, double seconds) {
  return static_cast<double>(samples) / seconds * 1e-6;
}

}  // namespace

procedural::NoiseSpec fbm4_spec() {
  tp::NoiseSpec spec;
  spec.basis.kind = tp::Basis::gradient;
  spec.basis.dimensions = 3;
  spec.fractal.kind = tp::Fractal::fbm;
  spec.fractal.frequency = 8.0;
  spec.fractal.octaves = 4.0;
  spec.fractal.lacunarity = 2.0;
  spec.fractal.gain = 0.5;
  return spec;
}

ThroughputResult measure_throughput(const procedural::NoiseSpec& spec, const TextureGrid& grid,
                                    const ThroughputSetup& setup,
                                    const std::function<void()>& after_round) {
  Outputs value_1t(grid.size(), false), value_2t(grid.size(), false);
  Outputs with_gradient(grid.size(), true);
  std::vector<float> single(grid.size()), peer;
  tbb::task_arena two_threads(2);

  std::vector<std::function<void()>> workloads = {
      serial_batches(spec, grid, setup.batch_size, setup.batch_passes, value_1t),
      parallel_batches(spec, grid, setup.batch_size, setup.batch_passes, value_2t, two_threads),
      serial_batches(spec, grid, setup.batch_size, setup.batch_passes, with_gradient),
      single_points(spec, grid, single),
  };
  auto libnoise = libnoise_workload(spec, grid, peer);
  if (libnoise) workloads.push_back(std::move(libnoise));

  const std::vector<double> seconds =
      interleaved_median_seconds(setup.repeats, workloads, after_round);
  ThroughputResult result;
  const std::size_t batch_samples = grid.size() * static_cast<std::size_t>(setup.batch_passes);
  result.batch_1t = msps(batch_samples, seconds[0]);
  result.batch_2t = msps(batch_samples, seconds[1]);
  result.gradient_cost_ratio = seconds[2] / seconds[0];
  result.single_point_1t = msps(grid.size(), seconds[3]);
  if (seconds.size() > 4) result.libnoise_1t = msps(grid.size(), seconds[4]);
  return result;
}

std::vector<PointSetThroughput> measure_point_sets(const procedural::NoiseSpec& spec,
                                                   const std::vector<const TextureGrid*>& sets,
                                                   const ThroughputSetup& setup,
                                                   const std::function<void()>& after_round) {
  std::vector<Outputs> outputs;
  outputs.reserve(sets.size());  // the workloads keep references into it
  std::vector<std::vector<float>> peers(sets.size());
  std::vector<std::function<void()>> workloads;
  // Per set, the index of its batch workload and of its libnoise one (none: -1).
  std::vector<std::pair<std::size_t, int>> index;
  for (std::size_t s = 0; s < sets.size(); ++s) {
    outputs.emplace_back(sets[s]->size(), false);
    index.emplace_back(workloads.size(), -1);
    workloads.push_back(
        serial_batches(spec, *sets[s], setup.batch_size, setup.batch_passes, outputs.back()));
    if (auto libnoise = libnoise_workload(spec, *sets[s], peers[s])) {
      index.back().second = static_cast<int>(workloads.size());
      workloads.push_back(std::move(libnoise));
    }
  }
  const std::vector<double> seconds =
      interleaved_median_seconds(setup.repeats, workloads, after_round);
  std::vector<PointSetThroughput> results(sets.size());
  for (std::size_t s = 0; s < sets.size(); ++s) {
    const auto [batch, libnoise] = index[s];
    const std::size_t samples = sets[s]->size() * static_cast<std::size_t>(setup.batch_passes);
    results[s].batch_1t = msps(samples, seconds[batch]);
    if (libnoise >= 0) {
      results[s].libnoise_1t = msps(sets[s]->size(), seconds[static_cast<std::size_t>(libnoise)]);
    }
  }
  return results;
}

}  // namespace texgen::bench
