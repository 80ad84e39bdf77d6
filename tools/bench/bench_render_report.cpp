// The table and the JSON of `texgen bench render`.

#include "bench_render_report.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace texgen::bench {
namespace {

nlohmann::json optional_number(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string verdict(bool met) {
  return met ? "met" : "MISSED";
}

/// One table row: figure, value, target, verdict.
std::string row(const std::string& key, const std::string& value, const std::string& target,
                const std::string& status) {
  char text[256];
  std::snprintf(text, sizeof text, "  %-22s %-18s %-24s %s\n", key.c_str(), value.c_str(),
                target.c_str(), status.c_str());
  return text;
}

std::string mrays(const std::optional<double>& value) {
  return value ? fixed(*value, 2) + " Mrays/s" : "n/a (noise)";
}

}  // namespace

std::string load_average() {
  std::ifstream file("/proc/loadavg");
  std::string one, five, fifteen;
  if (!(file >> one >> five >> fifteen)) return "unknown";
  return one + " " + five + " " + fifteen;
}

std::string format_table(const BenchRenderResult& r) {
  std::ostringstream out;
  const double per_thread_target = 40.0;
  out << "bench render: " << r.mesh << " (" << r.triangles << " triangles, marble atlas "
      << r.map_size << "^2), median of " << r.repeats << ", load average " << r.load_before
      << " -> " << r.load_after << " on " << r.threads_available << " hardware threads\n";
  out << row("figure", "value", "target", "");
  out << row("primary_mrays_1t", mrays(r.rays.primary_mrays_1t),
             ">= " + fixed(per_thread_target, 0) + " per thread",
             verdict(r.rays.primary_mrays_1t >= per_thread_target));
  out << row("shadow_mrays_1t", mrays(r.rays.shadow_mrays_1t), "", "");
  out << row("primary_mrays_2t", mrays(r.rays.primary_mrays_2t),
             ">= " + fixed(2 * per_thread_target, 0) + " (40 per thread)",
             verdict(r.rays.primary_mrays_2t >= 2 * per_thread_target));
  out << row("shadow_mrays_2t", mrays(r.rays.shadow_mrays_2t), "", "");
  out << row("preview_1024_s", fixed(r.preview.seconds, 3) + " s", "<= 0.25 s",
             r.preview.size == 1024 ? verdict(r.preview.seconds <= 0.25)
                                    : "(" + std::to_string(r.preview.size) + "^2, not 1024)");
  const ComparisonResult& c = r.comparison;
  out << row("povray_s", c.povray_seconds ? fixed(*c.povray_seconds, 3) + " s" : "null", "", "");
  out << row("texgen_same_scene_s", fixed(c.texgen_seconds, 3) + " s", "", "");
  out << row("ratio_vs_povray", c.ratio ? fixed(*c.ratio, 2) + "x" : "null", ">= 5x faster",
             c.ratio ? verdict(*c.ratio >= 5.0) : "not measured");
  out << "  rays: " << r.rays.frame_size << "^2 frame of the mesh; primary = all "
      << r.rays.primary_rays << " rays (misses count: every one is traced; " << r.rays.primary_hits
      << " hit), shadow = one per hit towards the key light (" << r.rays.shadow_rays
      << "), timed as shadow probe minus primary probe\n";
  out << "  preview: " << r.preview.size << "^2, baked marble maps, studio key + fill + rim "
      << "(shadowed), bump, 1 spp, " << kBenchThreads << " threads: " << r.preview.primary_rays
      << " primary + " << r.preview.shadow_rays << " shadow rays\n";
  out << "  same scene: unit sphere, marble, Phong, 1 shadowed point light, " << c.size << "^2, "
      << "no AA, " << c.threads << " threads each; texgen direct mode incl. mesh + BVH + PNG, "
      << "POV-Ray the whole process";
  if (c.povray_trace_seconds) {
    out << " (its own trace time " << fixed(*c.povray_trace_seconds, 3) << " s)";
  }
  const TexgenStages& t = c.texgen_stages;
  out << "\n  texgen stages: mesh " << fixed(t.mesh, 3) << " s, BVH " << fixed(t.bvh, 3)
      << " s, field " << fixed(t.field, 3) << " s, render " << fixed(t.render, 3) << " s, PNG "
      << fixed(t.png, 3) << " s";
  out << "\n  povray: " << (c.povray_version.empty() ? "" : c.povray_version + ", ")
      << c.povray_note << "\n";
  if (r.spp_chart) {
    out << "  spp chart (" << r.spp_chart->size << "^2 baked preview vs "
        << r.spp_chart->reference_spp << " spp):";
    for (const SppRow& s : r.spp_chart->rows) {
      out << "  " << s.spp << " spp " << fixed(s.seconds * 1e3, 1) << " ms rms "
          << fixed(s.rms_error, 5) << ";";
    }
    out << "\n";
  }
  if (r.direct_chart) {
    out << "  direct chart (" << r.direct_chart->size << "^2 vs direct at "
        << r.direct_chart->reference_spp << " spp):";
    for (const DirectRow& d : r.direct_chart->rows) {
      out << "  " << d.method << " "
          << (d.method == "direct" ? std::to_string(d.spp) + " spp"
                                   : std::to_string(d.map_size) + "^2")
          << " " << fixed(d.total_seconds() * 1e3, 1) << " ms rms " << fixed(d.rms_difference, 5);
      if (d.method == "baked") {
        out << " (vs direct 1 spp " << fixed(d.rms_vs_direct_same_spp, 5) << ")";
      }
      out << ";";
    }
    out << "\n";
  }
  out << "  whole run " << fixed(r.wall_seconds, 1) << " s (setup: atlas "
      << fixed(r.atlas_seconds, 2) << " s, bake " << fixed(r.bake_seconds, 2) << " s)\n";
  return out.str();
}

nlohmann::json to_json(const BenchRenderResult& r) {
  const ComparisonResult& c = r.comparison;
  nlohmann::json json = {
      {"primary_mrays_1t", r.rays.primary_mrays_1t},
      {"shadow_mrays_1t", optional_number(r.rays.shadow_mrays_1t)},
      {"primary_mrays_2t", r.rays.primary_mrays_2t},
      {"shadow_mrays_2t", optional_number(r.rays.shadow_mrays_2t)},
      {"preview_1024_s", r.preview.seconds},
      {"povray_s", optional_number(c.povray_seconds)},
      {"texgen_same_scene_s", c.texgen_seconds},
      {"ratio_vs_povray", optional_number(c.ratio)},
      {"targets",
       {{"primary_mrays_per_thread_min", 40.0},
        {"preview_1024_s_max", 0.25},
        {"ratio_vs_povray_min", 5.0}}},
      {"mesh", r.mesh},
      {"triangles", r.triangles},
      {"map_size", r.map_size},
      {"atlas_s", r.atlas_seconds},
      {"bake_s", r.bake_seconds},
      {"repeats", r.repeats},
      {"threads_available", r.threads_available},
      {"load_average_before", r.load_before},
      {"load_average_after", r.load_after},
      {"wall_s", r.wall_seconds},
      {"rays",
       {{"frame_size", r.rays.frame_size},
        {"primary_rays", r.rays.primary_rays},
        {"primary_hits", r.rays.primary_hits},
        {"primary_hit_fraction", r.rays.primary_rays ? static_cast<double>(r.rays.primary_hits) /
                                                           static_cast<double>(r.rays.primary_rays)
                                                     : 0.0},
        {"shadow_rays", r.rays.shadow_rays},
        {"note",
         "primary: every ray counts, misses too (all are traced); shadow: one occlusion ray "
         "per primary hit towards the key light, timed as the median of (shadow probe - "
         "primary probe) per round; null when that is not positive"}}},
      {"preview",
       {{"size", r.preview.size},
        {"spp", 1},
        {"threads", kBenchThreads},
        {"lights", "studio_lights(): key point, fill directional, rim point, all shadowed"},
        {"normals", "bump"},
        {"surface", "atlas-baked marble maps"},
        {"primary_rays", r.preview.primary_rays},
        {"shadow_rays", r.preview.shadow_rays}}},
      {"same_scene",
       {{"size", c.size},
        {"threads", c.threads},
        {"scene",
         "unit sphere, marble, Phong ks 0.5 exponent 40, one shadowed point light, 1 spp, no "
         "AA"},
        {"texgen", "direct mode (no bake); preview sphere mesh + BVH + field + render + PNG"},
        {"povray", "whole povray process: parse, render, PNG"},
        {"texgen_stages_s",
         {{"mesh", c.texgen_stages.mesh},
          {"bvh", c.texgen_stages.bvh},
          {"field", c.texgen_stages.field},
          {"render", c.texgen_stages.render},
          {"png", c.texgen_stages.png}}},
        {"povray_trace_s", optional_number(c.povray_trace_seconds)},
        {"povray_version", c.povray_version},
        {"povray_note", c.povray_note},
        {"texgen_primary_rays", c.texgen_primary_rays},
        {"texgen_shadow_rays", c.texgen_shadow_rays}}},
  };
  if (!c.image.empty()) json["same_scene"]["image"] = c.image.string();
  if (!r.preview_image.empty()) json["preview"]["image"] = r.preview_image.string();
  if (r.spp_chart) {
    nlohmann::json rows = nlohmann::json::array();
    for (const SppRow& s : r.spp_chart->rows) {
      rows.push_back({{"spp", s.spp}, {"seconds", s.seconds}, {"rms_error", s.rms_error}});
    }
    json["spp_chart"] = {{"size", r.spp_chart->size},
                         {"reference_spp", r.spp_chart->reference_spp},
                         {"reference_s", r.spp_chart->reference_seconds},
                         {"rows", rows}};
  }
  if (r.direct_chart) {
    nlohmann::json rows = nlohmann::json::array();
    for (const DirectRow& d : r.direct_chart->rows) {
      rows.push_back({{"method", d.method},
                      {"spp", d.spp},
                      {"map_size", d.map_size},
                      {"bake_s", d.bake_seconds},
                      {"render_s", d.render_seconds},
                      {"total_s", d.total_seconds()},
                      {"rms_difference", d.rms_difference},
                      {"rms_vs_direct_same_spp", d.rms_vs_direct_same_spp}});
    }
    json["direct_chart"] = {{"size", r.direct_chart->size},
                            {"reference_spp", r.direct_chart->reference_spp},
                            {"reference_s", r.direct_chart->reference_seconds},
                            {"rows", rows}};
  }
  return json;
}

}  // namespace texgen::bench
