// The granite tile in POV-Ray's scene language, and one timed povray run of it.

#include "bench_set_povray.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "child_process.hpp"
#include "texgen/core/error.hpp"

namespace texgen::bench {

namespace {

/// texgen granite's default ramp (procedural/src/pattern_granite.cpp): (t, sRGB hex).
struct RampStop {
  double t;
  unsigned hex;
};
constexpr RampStop kGraniteRamp[] = {{0.0, 0x5e5c62},   {0.1, 0x9a989e},  {0.14, 0xc4b4b0},
                                     {0.17, 0xc48a7c},  {0.27, 0xdba494}, {0.33, 0xa87a6e},
                                     {0.355, 0x2a2426}, {1.0, 0x121012}};

double srgb_to_linear(double encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

}  // namespace

std::string povray_granite_scene() {
  std::ostringstream text;
  text.precision(6);
  text << "// texgen bench set: texgen's granite tile as POV-Ray granite\n"
       << "#version 3.7;\n"
       << "global_settings { assumed_gamma 1.0 }\n"
       << "camera {\n  orthographic\n  location <0.5, 0.5, -1>\n  right x\n  up y\n"
       << "  look_at <0.5, 0.5, 0>\n}\n"
       << "plane {\n  z, 0\n  texture {\n    pigment {\n      granite\n      color_map {\n";
  for (const RampStop& stop : kGraniteRamp) {
    text << "        [" << stop.t << " color rgb <";
    for (int shift = 16; shift >= 0; shift -= 8) {
      text << srgb_to_linear(static_cast<double>((stop.hex >> shift) & 0xffu) / 255.0)
           << (shift > 0 ? ", " : ">]\n");
    }
  }
  // POV-Ray's granite samples its noise at 4 p; texgen's frequency 20 is 5 times that.
  text << "      }\n      scale 0.2\n    }\n"
       << "    finish { emission 1 diffuse 0 ambient 0 specular 0 }\n  }\n}\n";
  return text.str();
}

double time_povray_granite(const std::filesystem::path& povray, const std::filesystem::path& folder,
                           int size, int threads) {
  {
    std::ofstream scene(folder / "granite.pov");
    scene << povray_granite_scene();
    if (!scene) throw core::Error((folder / "granite.pov").string(), "cannot write the scene");
  }
  const std::string edge = std::to_string(size);
  const ChildRun run =
      run_child({povray.string(), "+Igranite.pov", "+Ogranite_povray.png", "+W" + edge, "+H" + edge,
                 "-A", "+WT" + std::to_string(threads), "+FN", "File_Gamma=sRGB", "-D", "-P"},
                folder, folder / "povray.log");
  return run.wall_seconds;
}

}  // namespace texgen::bench
