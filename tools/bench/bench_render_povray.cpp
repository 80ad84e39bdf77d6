// POV-Ray as a benchmark peer: locating it, the .pov text of the comparison scene, and timed
// runs of the whole povray process (bench::run_child) in a scratch folder.

#include "bench_render_povray.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <numbers>
#include <regex>
#include <sstream>
#include <vector>

#include <glm/geometric.hpp>

#include "child_process.hpp"
#include "texgen/core/error.hpp"

namespace texgen::bench {
namespace {

namespace fs = std::filesystem;

std::optional<fs::path> search_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::istringstream folders(path);
  for (std::string folder; std::getline(folders, folder, ':');) {
    const fs::path candidate = fs::path(folder.empty() ? "." : folder) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

std::string vec(const glm::dvec3& v) {
  std::ostringstream text;
  text.precision(17);
  text << "<" << v.x << ", " << v.y << ", " << v.z << ">";
  return text.str();
}

std::string rgb(const glm::vec3& c) {
  return "rgb " + vec(glm::dvec3(c));
}

double srgb_to_linear(double encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

/// texgen marble's default colour ramp: (t, sRGB hex) with t = (1 + sin(2 pi phase)) / 2.
struct RampStop {
  double t;
  unsigned hex;
};
constexpr RampStop kMarbleRamp[] = {
    {0.0, 0x3a3a3e}, {0.02, 0x6b6b70}, {0.08, 0xb4b4b6}, {0.3, 0xdcdcdc}, {1.0, 0xf6f5f2}};

std::string color_map() {
  std::ostringstream text;
  text.precision(6);
  text << "color_map {\n";
  for (const RampStop& stop : kMarbleRamp) {
    // POV-Ray's marble wave is a triangle, uniform over [0, 1]; the share of the phase
    // where (1 + sin) / 2 < t is acos(1 - 2 t) / pi.
    const double position = std::acos(1.0 - 2.0 * stop.t) / std::numbers::pi;
    text << "        [" << position << " color rgb <";
    for (int shift = 16; shift >= 0; shift -= 8) {
      text << srgb_to_linear(static_cast<double>((stop.hex >> shift) & 0xffu) / 255.0)
           << (shift > 0 ? ", " : ">]\n");
    }
  }
  text << "      }";
  return text.str();
}

std::string read_file(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

}  // namespace

PovrayLocation locate_povray(const std::string& requested, bool allow_install) {
  PovrayLocation out;
  if (!requested.empty()) {
    if (::access(requested.c_str(), X_OK) == 0) {
      out.executable = fs::path(requested);
      out.note = "given by --povray";
    } else {
      out.note = "--povray " + requested + " is not an executable file";
    }
    return out;
  }
  if ((out.executable = search_path("povray"))) {
    out.note = "found on PATH";
    return out;
  }
  const std::string how = "install it with `apt-get install povray` (Debian package povray)";
  if (!allow_install) {
    out.note = "povray not found on PATH; " + how;
  } else if (::geteuid() != 0) {
    out.note = "povray not found on PATH and not running as root; " + how;
  } else {
    std::cerr << "bench render: povray not found, running `apt-get install -y povray`\n";
    const int status = std::system("apt-get install -y povray 1>&2");
    out.executable = search_path("povray");
    out.note = out.executable ? "installed now with apt-get install -y povray"
                              : "povray not found and `apt-get install -y povray` failed (status " +
                                    std::to_string(status) + "); " + how;
  }
  return out;
}

std::string povray_scene_text(const ComparisonScene& scene) {
  const surfaces::Camera& camera = scene.camera;
  // texgen marble's defaults: veins across direction (1, 0.5, 0.25) at 2 cycles per unit,
  // turbulence of strength 1 vein period, 6 octaves, lacunarity 2, gain 0.5, frequency 2.
  const glm::dvec3 u = glm::normalize(glm::dvec3(1.0, 0.5, 0.25));
  const glm::dvec3 w = glm::normalize(glm::cross(u, glm::dvec3(0.0, 1.0, 0.0)));
  const glm::dvec3 v = glm::cross(w, u);
  std::ostringstream text;
  text.precision(17);
  text << "// texgen bench render: the comparison scene (unit sphere, marble, Phong, 1 light)\n"
       << "#version 3.7;\n"
       << "global_settings { assumed_gamma 1.0 ambient_light rgb 1 }\n"
       // right -x: texgen's right-handed frame, so both images show the same side.
       << "camera {\n  perspective\n  location " << vec(camera.eye) << "\n"
       << "  right -x\n  up y\n  sky " << vec(camera.up) << "\n"
       << "  angle " << camera.vertical_fov_degrees << "\n"
       << "  look_at " << vec(camera.target) << "\n}\n"
       << "light_source { " << vec(scene.light.position) << " color " << rgb(scene.light.diffuse)
       << " }\n"
       << "background { color " << rgb(scene.background) << " }\n"
       << "sphere {\n  <0, 0, 0>, 1\n  texture {\n"
       << "    pigment {\n      marble\n      turbulence 1 octaves 6 lambda 2 omega 0.5\n      "
       << color_map() << "\n"
       << "      scale 0.5\n"
       << "      matrix <" << u.x << ", " << u.y << ", " << u.z << ", " << v.x << ", " << v.y
       << ", " << v.z << ", " << w.x << ", " << w.y << ", " << w.z << ", 0, 0, 0>\n    }\n"
       << "    finish { ambient " << scene.global_ambient.x << " diffuse " << scene.material.kd.x
       << " phong " << scene.material.ks.x << " phong_size " << scene.material.shininess
       << " specular 0 }\n"
       << "  }\n}\n";
  return text.str();
}

PovrayRun run_povray(const fs::path& executable, const fs::path& folder,
                     const ComparisonScene& scene, int threads) {
  const std::string size = std::to_string(scene.size);
  std::vector<std::string> arguments{executable.string(),
                                     "+Iscene.pov",
                                     "+Opovray.png",
                                     "+W" + size,
                                     "+H" + size,
                                     "-A",  // no antialiasing
                                     "+WT" + std::to_string(threads),
                                     "+FN",  // PNG
                                     "File_Gamma=sRGB",
                                     "-D",  // no preview window
                                     "-P"};
  PovrayRun run;
  run.wall_seconds = run_child(arguments, folder, folder / "povray.log").wall_seconds;
  const std::string output = read_file(folder / "povray.log");
  std::smatch match;
  if (std::regex_search(output, match, std::regex(R"(Ray Tracer Version (\S+))"))) {
    run.version = match[1];
  }
  if (std::regex_search(output, match, std::regex(R"(Trace Time:[^(]*\(([0-9.]+) seconds\))"))) {
    run.trace_seconds = std::stod(match[1]);
  }
  return run;
}

}  // namespace texgen::bench
