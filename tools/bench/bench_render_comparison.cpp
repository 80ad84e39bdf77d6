// texgen against POV-Ray: the same sphere, timed run by run in a scratch folder, and the two
// images side by side for a human to compare.

#include "bench_render_comparison.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <nlohmann/json.hpp>

#include "bench_render_povray.hpp"
#include "bench_timing.hpp"
#include "texgen/core/error.hpp"
#include "texgen/procedural/solid.hpp"
#include "texgen/surfaces/preview/output.hpp"

namespace texgen::bench {
namespace {

namespace fs = std::filesystem;

/// A folder that is removed with everything in it when it goes out of scope.
class ScratchFolder {
 public:
  ScratchFolder()
      : path_(fs::temp_directory_path() / ("texgen_bench_render_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// POV-Ray's sRGB PNG as a linear-RGB frame (so side_by_side and write_preview treat it
/// like texgen's).
surfaces::PreviewFrame read_srgb_png(const fs::path& path) {
  OIIO::ImageBuf file(path.string());
  if (!file.read(0, 0, true, OIIO::TypeDesc::FLOAT) || file.nchannels() < 3) {
    throw core::Error(path.string(), "cannot read POV-Ray's image: " + file.geterror());
  }
  const int width = file.spec().width, height = file.spec().height;
  std::vector<float> values(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  OIIO::ROI rgb = file.roi();
  rgb.chbegin = 0;
  rgb.chend = 3;
  file.get_pixels(rgb, OIIO::TypeDesc::FLOAT, values.data());
  for (float& v : values) {
    const double e = static_cast<double>(v);
    v = static_cast<float>(e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4));
  }
  surfaces::PreviewFrame frame;
  frame.color.reset(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT));
  frame.color.set_pixels(frame.color.roi(), OIIO::TypeDesc::FLOAT, values.data());
  return frame;
}

}  // namespace

surfaces::PreviewFrame render_comparison_texgen(const ComparisonScene& scene, const fs::path& png,
                                                TexgenStages* stages) {
  TexgenStages times;
  auto mark = std::chrono::steady_clock::now();
  const auto lap = [&mark](double& stage) {
    stage = seconds_since(mark);
    mark = std::chrono::steady_clock::now();
  };
  const surfaces::SurfaceMesh mesh = surfaces::preview_sphere_mesh_for_view(scene.size);
  lap(times.mesh);
  const surfaces::PreviewScene preview_scene(mesh);
  lap(times.bvh);
  const std::unique_ptr<core::Field> marble =
      procedural::make_solid("marble", nlohmann::json::object(), {});
  lap(times.field);
  surfaces::PreviewSurface surface;
  surface.field = marble.get();
  surface.material = scene.material;
  surface.normals = surfaces::NormalSource::geometric;
  surfaces::LightRig lights;
  lights.global_ambient = scene.global_ambient;
  lights.lights.push_back(scene.light);
  surfaces::RenderSettings settings;
  settings.width = scene.size;
  settings.height = scene.size;
  settings.spp = 1;
  settings.threads = kBenchThreads;
  settings.background = scene.background;
  surfaces::PreviewFrame frame =
      surfaces::render_preview(preview_scene, surface, lights, scene.camera, settings);
  lap(times.render);
  if (!png.empty()) surfaces::write_preview(frame, png);
  lap(times.png);
  if (stages) *stages = times;
  return frame;
}

ComparisonResult compare_with_povray(const ComparisonOptions& options,
                                     const std::function<void()>& after_run) {
  const ComparisonScene scene = comparison_scene(options.size);
  ComparisonResult out;
  out.size = options.size;
  out.threads = kBenchThreads;
  const ScratchFolder scratch;
  const fs::path texgen_png = scratch.path() / "texgen.png";

  const PovrayLocation povray = locate_povray(options.povray, options.install);
  out.povray_note = povray.note;
  if (povray.executable) {
    std::ofstream(scratch.path() / "scene.pov", std::ios::binary) << povray_scene_text(scene);
  }

  surfaces::PreviewFrame texgen_frame = render_comparison_texgen(scene, texgen_png);  // warm-up
  bool povray_ok = static_cast<bool>(povray.executable);
  if (povray_ok) {
    try {
      out.povray_version =
          run_povray(*povray.executable, scratch.path(), scene, kBenchThreads).version;  // warm-up
    } catch (const core::Error& error) {
      povray_ok = false;
      out.povray_note = std::string("povray failed: ") + error.what();
    }
  }
  std::vector<double> texgen_times, povray_times, povray_trace_times;
  std::vector<std::vector<double>> stage_times(5);
  for (int run = 0; run < options.repeats; ++run) {
    TexgenStages stages;
    const auto start = std::chrono::steady_clock::now();
    texgen_frame = render_comparison_texgen(scene, texgen_png, &stages);
    clobber_memory();
    texgen_times.push_back(seconds_since(start));
    const double values[] = {stages.mesh, stages.bvh, stages.field, stages.render, stages.png};
    for (std::size_t i = 0; i < stage_times.size(); ++i) stage_times[i].push_back(values[i]);
    if (povray_ok) {
      try {
        const PovrayRun pov = run_povray(*povray.executable, scratch.path(), scene, kBenchThreads);
        povray_times.push_back(pov.wall_seconds);
        if (pov.trace_seconds) povray_trace_times.push_back(*pov.trace_seconds);
      } catch (const core::Error& error) {
        povray_ok = false;
        out.povray_note = std::string("povray failed: ") + error.what();
      }
    }
    if (after_run) after_run();
  }
  out.texgen_seconds = median(texgen_times);
  out.texgen_stages = {median(stage_times[0]), median(stage_times[1]), median(stage_times[2]),
                       median(stage_times[3]), median(stage_times[4])};
  out.texgen_primary_rays = texgen_frame.stats.primary_rays;
  out.texgen_shadow_rays = texgen_frame.stats.shadow_rays;
  if (povray_ok) {
    out.povray_seconds = median(povray_times);
    if (!povray_trace_times.empty()) out.povray_trace_seconds = median(povray_trace_times);
    if (out.texgen_seconds > 0.0) out.ratio = *out.povray_seconds / out.texgen_seconds;
  }

  if (!options.images.empty()) {
    std::vector<surfaces::PreviewFrame> frames;
    frames.push_back(std::move(texgen_frame));
    if (povray_ok) frames.push_back(read_srgb_png(scratch.path() / "povray.png"));
    out.image = options.images / (povray_ok ? "texgen_vs_povray.png" : "texgen_only.png");
    surfaces::write_preview(surfaces::side_by_side(frames), out.image);
  }
  return out;
}

}  // namespace texgen::bench
