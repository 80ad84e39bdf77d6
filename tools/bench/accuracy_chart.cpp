#include "accuracy_chart.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>

#include "bench_timing.hpp"

namespace texgen::bench {
namespace {

namespace tp = texgen::procedural;

constexpr double kPlaneZ = 0.37;

/// splitmix64: a well-mixed, deterministic 64-bit hash for jitter.
std::uint64_t mix(std::uint64_t v) {
  v += 0x9E3779B97F4A7C15ull;
  v = (v ^ (v >> 30)) * 0xBF58476D1CE4E5B9ull;
  v = (v ^ (v >> 27)) * 0x94D049BB133111EBull;
  return v ^ (v >> 31);
}

/// Uniform in [0, 1) from the top 53 bits of a hash.
double unit_from(std::uint64_t hash) {
  return static_cast<double>(hash >> 11) * 0x1.0p-53;
}

int samples_per_axis(int spp) {
  return static_cast<int>(std::lround(std::sqrt(static_cast<double>(spp))));
}

}  // namespace

procedural::NoiseSpec chart_noise_spec(const ChartScene& scene) {
  tp::NoiseSpec spec;
  spec.basis.kind = tp::Basis::gradient;
  spec.basis.dimensions = 3;
  spec.fractal.kind = tp::Fractal::fbm;
  spec.fractal.octaves = scene.octaves;
  spec.fractal.frequency = scene.size / (4.0 * std::numbers::pi);
  spec.fractal.lacunarity = 2.0;
  spec.fractal.gain = 0.5;
  return spec;
}

std::vector<ChartMethod> chart_methods() {
  return {
      {"point sampling", 1, 0.0, false},      {"supersampling", 1, 0.0, true},
      {"supersampling", 4, 0.0, true},        {"supersampling", 16, 0.0, true},
      {"supersampling", 64, 0.0, true},       {"band-limited", 1, 1.0, false},
      {"band-limited + 4 spp", 4, 0.5, true},
  };
}

std::vector<float> render_chart_image(const ChartScene& scene, const ChartMethod& method) {
  const tp::NoiseSpec spec = chart_noise_spec(scene);
  const int n = samples_per_axis(method.spp);
  const auto size = static_cast<std::size_t>(scene.size);
  const auto spp = static_cast<std::size_t>(n * n);
  const double pixel = 1.0 / scene.size;
  const auto footprint = static_cast<float>(method.footprint_pixels * pixel);

  // One image row per batch call: size * spp samples, pixel-major.
  const std::size_t row_samples = size * spp;
  std::vector<double> xs(row_samples), ys(row_samples), zs(row_samples, kPlaneZ);
  std::vector<float> footprints(row_samples, footprint), values(row_samples);
  std::vector<float> image(size * size);

  for (std::size_t j = 0; j < size; ++j) {
    for (std::size_t i = 0; i < size; ++i) {
      for (std::size_t s = 0; s < spp; ++s) {
        const std::size_t k = i * spp + s;
        double jx = 0.5, jy = 0.5;
        if (method.jittered) {
          // Seeded by the sample count too, so no method shares jitter with the reference.
          const std::uint64_t h = mix(mix((j * size + i) * 0x10000u + s) + spp);
          jx = unit_from(h);
          jy = unit_from(mix(h));
        }
        const double sx = (static_cast<double>(s % static_cast<std::size_t>(n)) + jx) / n;
        const double sy = (static_cast<double>(s / static_cast<std::size_t>(n)) + jy) / n;
        xs[k] = (static_cast<double>(i) + sx) * pixel;
        ys[k] = (static_cast<double>(j) + sy) * pixel;
      }
    }
    tp::PointBatch points;
    points.count = row_samples;
    points.x = xs.data();
    points.y = ys.data();
    points.z = zs.data();
    points.footprint = footprint > 0.0f ? footprints.data() : nullptr;
    tp::SampleBatch out;
    out.value = values.data();
    tp::evaluate(spec, points, out);
    for (std::size_t i = 0; i < size; ++i) {
      double sum = 0.0;
      for (std::size_t s = 0; s < spp; ++s) sum += static_cast<double>(values[i * spp + s]);
      image[j * size + i] = static_cast<float>(sum / static_cast<double>(spp));
    }
  }
  return image;
}

double rms_difference(const std::vector<float>& a, const std::vector<float>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = static_cast<double>(a[i]) - static_cast<double>(b[i]);
    sum += d * d;
  }
  return a.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(a.size()));
}

std::vector<ChartRow> run_accuracy_chart(const ChartScene& scene, core::Progress& progress) {
  const ChartMethod reference_method{"reference", scene.reference_spp, 0.0, true};
  const std::vector<float> reference = render_chart_image(scene, reference_method);
  progress.advance(1);

  std::vector<ChartRow> rows;
  for (const ChartMethod& method : chart_methods()) {
    std::vector<float> image;
    const double seconds =
        median_seconds(scene.repeats, [&] { image = render_chart_image(scene, method); });
    rows.push_back({method.name, method.spp, seconds * 1e3, rms_difference(image, reference)});
    progress.advance(1);
  }
  return rows;
}

}  // namespace texgen::bench
