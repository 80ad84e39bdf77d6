// The renderer's charts: spp against error against time, and direct mode against baked maps.

#include "bench_render_charts.hpp"

#include <cmath>
#include <memory>
#include <vector>

#include "bench_render_preview.hpp"
#include "bench_timing.hpp"
#include "texgen/core/error.hpp"
#include "texgen/core/progress.hpp"
#include "texgen/surfaces/bake/atlas_bake.hpp"

namespace texgen::bench {
namespace {

constexpr int kChartSpp[] = {1, 2, 4, 8, 16, 32};

std::vector<float> rgb_pixels(const OIIO::ImageBuf& image) {
  const OIIO::ImageSpec& spec = image.spec();
  std::vector<float> values(static_cast<std::size_t>(spec.width) *
                            static_cast<std::size_t>(spec.height) * 3);
  OIIO::ROI rgb = image.roi();
  rgb.chbegin = 0;
  rgb.chend = 3;
  image.get_pixels(rgb, OIIO::TypeDesc::FLOAT, values.data());
  return values;
}

void call(const std::function<void()>& step) {
  if (step) step();
}

}  // namespace

double rms_difference(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b) {
  if (a.spec().width != b.spec().width || a.spec().height != b.spec().height) {
    throw core::Error("rms_difference", "the two images differ in size");
  }
  const std::vector<float> x = rgb_pixels(a), y = rgb_pixels(b);
  double sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d = static_cast<double>(x[i]) - static_cast<double>(y[i]);
    sum += d * d;
  }
  return x.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(x.size()));
}

SppChart run_spp_chart(const TexturedBenchScene& scene, int size, int reference_spp, int repeats,
                       const std::function<void()>& after_step) {
  SppChart chart;
  chart.size = size;
  chart.reference_spp = reference_spp;
  surfaces::PreviewFrame reference =
      render_bench_frame(scene, scene.maps.get(), size, reference_spp);
  chart.reference_seconds = reference.stats.seconds;
  call(after_step);
  for (const int spp : kChartSpp) {
    surfaces::PreviewFrame frame;
    SppRow row;
    row.spp = spp;
    row.seconds = median_seconds(
        repeats, [&] { frame = render_bench_frame(scene, scene.maps.get(), size, spp); });
    row.rms_error = rms_difference(frame.color, reference.color);
    chart.rows.push_back(row);
    call(after_step);
  }
  return chart;
}

DirectChart run_direct_chart(const TexturedBenchScene& scene, int size, int reference_spp,
                             const std::vector<int>& bake_sizes, int repeats,
                             const std::function<void()>& after_step) {
  DirectChart chart;
  chart.size = size;
  chart.reference_spp = reference_spp;
  const surfaces::PreviewFrame reference = render_bench_frame(scene, nullptr, size, reference_spp);
  chart.reference_seconds = reference.stats.seconds;
  call(after_step);

  surfaces::PreviewFrame direct_1spp;
  for (const int spp : {1, 4}) {
    surfaces::PreviewFrame frame;
    DirectRow row;
    row.method = "direct";
    row.spp = spp;
    row.render_seconds =
        median_seconds(repeats, [&] { frame = render_bench_frame(scene, nullptr, size, spp); });
    row.rms_difference = rms_difference(frame.color, reference.color);
    chart.rows.push_back(row);
    if (spp == 1) direct_1spp = std::move(frame);
    call(after_step);
  }
  for (const int map_size : bake_sizes) {
    surfaces::AtlasBakeOptions bake_options;
    bake_options.size = map_size;
    std::unique_ptr<surfaces::PreviewMaps> maps;
    DirectRow row;
    row.method = "baked";
    row.map_size = map_size;
    row.bake_seconds = median_seconds(repeats, [&] {
      const surfaces::AtlasBake bake = surfaces::bake_atlas(
          *scene.field, scene.mesh, bake_options, kBenchThreads, core::Progress::silent());
      maps = std::make_unique<surfaces::PreviewMaps>(bake.set);
    });
    surfaces::PreviewFrame frame;
    row.render_seconds =
        median_seconds(repeats, [&] { frame = render_bench_frame(scene, maps.get(), size, 1); });
    row.rms_difference = rms_difference(frame.color, reference.color);
    row.rms_vs_direct_same_spp = rms_difference(frame.color, direct_1spp.color);
    chart.rows.push_back(row);
    call(after_step);
  }
  return chart;
}

LogLogPlot spp_plot(const SppChart& chart, const std::string& scene_name) {
  LogLogPlot plot;
  plot.title = "Preview of " + scene_name + ", " + std::to_string(chart.size) +
               "^2, 3 lights, bump: samples per pixel";
  plot.x_label = "median wall time, ms (" + std::to_string(kBenchThreads) + " threads)";
  plot.y_label = "RMS error vs " + std::to_string(chart.reference_spp) + " spp (linear RGB)";
  plot.series.push_back({"stratified supersampling", "#1f77b4", true});
  for (const SppRow& row : chart.rows) {
    if (!(row.rms_error > 0.0) || !(row.seconds > 0.0)) continue;
    plot.points.push_back({row.seconds * 1e3, row.rms_error, std::to_string(row.spp) + " spp", 0});
  }
  return plot;
}

LogLogPlot direct_plot(const DirectChart& chart, const std::string& scene_name) {
  LogLogPlot plot;
  plot.title =
      "Direct mode vs baked maps, " + scene_name + ", " + std::to_string(chart.size) + "^2";
  plot.x_label = "median wall time, ms (baked: bake + render; direct: render)";
  plot.y_label = "RMS difference vs direct at " + std::to_string(chart.reference_spp) + " spp";
  plot.series.push_back({"direct (field at every hit)", "#d62728", true});
  plot.series.push_back({"baked atlas maps, 1 spp", "#1f77b4", true});
  for (const DirectRow& row : chart.rows) {
    if (!(row.rms_difference > 0.0) || !(row.total_seconds() > 0.0)) continue;
    const bool direct = row.method == "direct";
    const std::string label =
        direct ? std::to_string(row.spp) + " spp" : std::to_string(row.map_size) + "^2";
    plot.points.push_back(
        {row.total_seconds() * 1e3, row.rms_difference, label, direct ? std::size_t{0} : 1});
  }
  return plot;
}

}  // namespace texgen::bench
