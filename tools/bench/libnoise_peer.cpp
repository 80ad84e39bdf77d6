// The libnoise peer of the throughput benchmark (an empty workload without libnoise).

#include <vector>

#include "noise_throughput.hpp"

#ifdef TEXGEN_HAVE_LIBNOISE
#include <libnoise/noise.h>

#include "bench_timing.hpp"
#endif

namespace texgen::bench {

std::function<void()> libnoise_workload(const procedural::NoiseSpec& spec, const TextureGrid& grid,
                                        std::vector<float>& out) {
#ifdef TEXGEN_HAVE_LIBNOISE
  out.resize(grid.size());
  const int octaves = static_cast<int>(spec.fractal.octaves);
  const double base_frequency = spec.fractal.frequency;
  const double lacunarity = spec.fractal.lacunarity;
  const double gain = spec.fractal.gain;
  // What libnoise's Perlin module does per octave, minus its option plumbing: the raw
  // coherent-noise function at the octave's frequency, the seed advanced per octave.
  return [&grid, &out, octaves, base_frequency, lacunarity, gain] {
    for (std::size_t i = 0; i < grid.size(); ++i) {
      double frequency = base_frequency;
      double amplitude = 1.0;
      double sum = 0.0;
      for (int octave = 0; octave < octaves; ++octave) {
        sum += amplitude *
               noise::GradientCoherentNoise3D(grid.x[i] * frequency, grid.y[i] * frequency,
                                              grid.z[i] * frequency, octave, noise::QUALITY_STD);
        frequency *= lacunarity;
        amplitude *= gain;
      }
      out[i] = static_cast<float>(sum);
    }
    do_not_optimize(out.data());
  };
#else
  (void)spec;
  (void)grid;
  (void)out;
  return {};
#endif
}

}  // namespace texgen::bench
