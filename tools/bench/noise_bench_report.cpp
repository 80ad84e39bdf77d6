#include "noise_bench_report.hpp"

#include <cmath>
#include <cstdio>
#include <map>

namespace texgen::bench {
namespace {

std::optional<double> ratio(double numerator, const std::optional<double>& denominator) {
  if (!denominator || *denominator <= 0.0) return std::nullopt;
  return numerator / *denominator;
}

nlohmann::json optional_number(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

/// One table line: what, value, unit, target, verdict ("" when there is no target).
std::string line(const std::string& what, const std::optional<double>& value,
                 const std::string& unit, const std::string& target, bool met) {
  char text[160];
  if (!value) {
    std::snprintf(text, sizeof text, "  %-34s %10s  %-11s\n", what.c_str(), "n/a", unit.c_str());
    return text;
  }
  std::snprintf(text, sizeof text, "  %-34s %10.2f  %-11s %-10s %s\n", what.c_str(), *value,
                unit.c_str(), target.c_str(), target.empty() ? "" : (met ? "met" : "MISSED"));
  return text;
}

}  // namespace

nlohmann::json to_json(const NoiseBenchResult& r) {
  const ThroughputResult& t = r.throughput;
  nlohmann::json json = {
      {"fbm4_msps_1t", t.batch_1t},
      {"fbm4_msps_2t", t.batch_2t},
      {"libnoise_msps_1t", optional_number(t.libnoise_1t)},
      {"ratio_vs_libnoise", optional_number(ratio(t.batch_1t, t.libnoise_1t))},
      {"gradient_cost_ratio", t.gradient_cost_ratio},
      {"single_point_msps_1t", t.single_point_1t},
      {"single_point_vs_libnoise", optional_number(ratio(t.single_point_1t, t.libnoise_1t))},
      {"simd_target", r.simd_target},
      {"repeats", r.repeats},
      {"points", r.points},
      {"batch_passes", r.batch_passes},
      {"threads_available", r.threads_available},
  };
  const auto add_point_set = [&json](const std::optional<PointSetThroughput>& set,
                                     const std::string& suffix) {
    if (!set) return;
    json["fbm4_msps_1t_" + suffix] = set->batch_1t;
    json["libnoise_msps_1t_" + suffix] = optional_number(set->libnoise_1t);
    json["ratio_vs_libnoise_" + suffix] = optional_number(ratio(set->batch_1t, set->libnoise_1t));
  };
  add_point_set(r.grid, "grid1000");
  add_point_set(r.surface, "surface");
  if (r.grid || r.surface) json["positions_points"] = r.positions_points;
  if (r.surface) {
    json["surface_mesh"] = r.surface_source;
    json["surface_atlas_size"] = r.surface_atlas_size;
  }
  if (!r.chart.empty()) {
    nlohmann::json rows = nlohmann::json::array();
    for (const ChartRow& row : r.chart) {
      rows.push_back(
          {{"method", row.method}, {"spp", row.spp}, {"ms", row.ms}, {"rms_error", row.rms_error}});
    }
    json["chart"] = std::move(rows);
    json["chart_size"] = r.chart_scene.size;
  }
  return json;
}

std::string format_table(const NoiseBenchResult& r) {
  const ThroughputResult& t = r.throughput;
  std::string out;
  char head[200];
  std::snprintf(head, sizeof head,
                "texgen bench noise: 3D gradient fBm, 4 octaves; %zu points, median of %d, "
                "SIMD %s, %u hardware threads\n",
                r.points, r.repeats, r.simd_target.c_str(), r.threads_available);
  out += head;
  const double speedup = t.batch_1t > 0.0 ? t.batch_2t / t.batch_1t : 0.0;
  const auto vs_libnoise = ratio(t.batch_1t, t.libnoise_1t);
  const auto single_vs = ratio(t.single_point_1t, t.libnoise_1t);
  out += line("batch, value, 1 thread", t.batch_1t, "Msamples/s", ">= 250", t.batch_1t >= 250.0);
  out += line("batch, value, 2 threads", t.batch_2t, "Msamples/s", "", false);
  out += line("  2-thread speed-up", speedup, "x", ">= 1.8", speedup >= 1.8);
  out += line("batch, value+gradient / value", t.gradient_cost_ratio, "x time", "<= 2",
              t.gradient_cost_ratio <= 2.0);
  out += line("single point, 1 thread", t.single_point_1t, "Msamples/s", "", false);
  out += line("libnoise (4 octaves by hand)", t.libnoise_1t, "Msamples/s", "", false);
  out += line("  batch vs libnoise", vs_libnoise, "x", "", false);
  out += line("  single point vs libnoise", single_vs, "x", ">= 1", single_vs && *single_vs >= 1.0);

  const auto point_set_lines = [&out](const std::optional<PointSetThroughput>& set,
                                      const std::string& what) {
    if (!set) return;
    const auto vs = ratio(set->batch_1t, set->libnoise_1t);
    out += line(what + ", 1 thread", set->batch_1t, "Msamples/s", "", false);
    out += line("  libnoise on the same points", set->libnoise_1t, "Msamples/s", "", false);
    out += line("  batch vs libnoise", vs, "x", ">= 18", vs && *vs >= 18.0);
  };
  if (r.grid) {
    const auto width =
        static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(r.positions_points))));
    point_set_lines(r.grid, "grid " + std::to_string(width) + " wide");
  }
  if (r.surface) {
    out += "  surface points: " + std::to_string(r.positions_points) + " texel positions of a " +
           std::to_string(r.surface_atlas_size) + "^2 atlas of " + r.surface_source + "\n";
    point_set_lines(r.surface, "surface");
  }
  if (!r.chart.empty()) {
    std::snprintf(head, sizeof head,
                  "\nspeed vs accuracy: %dx%d image, %d-octave fBm, 1 thread, RMS error vs "
                  "%d-spp box-filtered reference\n  %-22s %5s %12s %12s\n",
                  r.chart_scene.size, r.chart_scene.size, r.chart_scene.octaves,
                  r.chart_scene.reference_spp, "method", "spp", "ms", "rms error");
    out += head;
    for (const ChartRow& row : r.chart) {
      char text[160];
      std::snprintf(text, sizeof text, "  %-22s %5d %12.2f %12.6f\n", row.method.c_str(), row.spp,
                    row.ms, row.rms_error);
      out += text;
    }
  }
  return out;
}

LogLogPlot chart_plot(const NoiseBenchResult& r) {
  LogLogPlot plot;
  const ChartScene& scene = r.chart_scene;
  plot.title = "texgen noise: speed vs accuracy (" + std::to_string(scene.size) + "x" +
               std::to_string(scene.size) + " image, " + std::to_string(scene.octaves) +
               "-octave fBm)";
  plot.x_label = "time to render the image, ms (1 thread, median)";
  plot.y_label = "RMS error vs " + std::to_string(scene.reference_spp) + "-spp reference";
  const std::map<std::string, PlotSeries> styles = {
      {"point sampling", {"point sampling (pixel centre)", "#d62728", false}},
      {"supersampling", {"supersampling (stratified)", "#1f77b4", true}},
      {"band-limited", {"band-limited (footprint = pixel)", "#2ca02c", false}},
      {"band-limited + 4 spp", {"band-limited + 4 spp (footprint = pixel/2)", "#9467bd", false}},
  };
  std::map<std::string, std::size_t> series_of;
  for (const ChartRow& row : r.chart) {
    if (!series_of.count(row.method)) {
      series_of[row.method] = plot.series.size();
      const auto style = styles.find(row.method);
      plot.series.push_back(style != styles.end() ? style->second
                                                  : PlotSeries{row.method, "#7f7f7f", false});
    }
    plot.points.push_back(
        {row.ms, row.rms_error, std::to_string(row.spp) + " spp", series_of[row.method]});
  }
  return plot;
}

}  // namespace texgen::bench
