// The reaction-diffusion systems' parameter declarations and make_system().

#include "texgen/surfaces/reaction_diffusion/system.hpp"

#include "texgen/core/data_directory.hpp"
#include "texgen/core/error.hpp"

namespace texgen::surfaces::rd {
namespace {

using procedural::choice_parameter;
using procedural::number_parameter;
using procedural::ParameterInfo;
using procedural::PatternInfo;
using procedural::ramp_parameter;

nlohmann::json ramp(std::initializer_list<std::pair<double, const char*>> stops) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [t, color] : stops) out.push_back({{"t", t}, {"color", color}});
  return out;
}

/// Parameters every system has: scale, resolution, stepping and look.
void add_common(std::vector<ParameterInfo>& p, double domain, double tolerance, double max_time,
                const char* show, nlohmann::json default_ramp) {
  p.push_back(number_parameter("domain", "pattern units",
                               "pattern units across the tile (2D) or the mesh's largest extent",
                               domain, 1.0, 1e5));
  p.push_back(number_parameter("edges_per_wavelength", "",
                               "simulation cells (2D) or mesh edges per predicted wavelength", 10.0,
                               3.0, 64.0));
  p.push_back(number_parameter("tolerance", "concentration / time unit",
                               "steady state: every |da/dt| and |db/dt| below this", tolerance,
                               1e-12, 1.0));
  p.push_back(number_parameter("max_time", "time units",
                               "time simulated at most per stage (stops earlier at steady state)",
                               max_time, 1.0, 1e8));
  p.push_back(choice_parameter("scheme",
                               "time stepping: auto (chosen from the stability limits), explicit "
                               "(forward Euler) or imex (implicit diffusion, explicit reaction)",
                               "auto", {"auto", "explicit", "imex"}));
  p.push_back(number_parameter("dt", "time units",
                               "time step; 0 = the largest stable step of the chosen scheme", 0.0,
                               0.0, 1e4));
  p.push_back(number_parameter("anisotropy", "",
                               "diffusion along the direction field (meshes) or the angle (2D) "
                               "over diffusion across it; 1 = isotropic, > 1 stretches the "
                               "pattern along it",
                               1.0, 1.0, 64.0));
  p.push_back(number_parameter("angle", "degrees",
                               "2D with anisotropy > 1: the direction the pattern stretches "
                               "along, counter-clockwise from the tile's x axis",
                               0.0, -360.0, 360.0));
  p.push_back(choice_parameter("direction",
                               "on meshes with anisotropy > 1: what the pattern follows: an "
                               "object axis (x, y, z) projected onto the surface, or the least "
                               "principal curvature",
                               "y", {"x", "y", "z", "curvature"}));
  p.push_back(choice_parameter("show", "species mapped to colour and height", show, {"a", "b"}));
  p.push_back(choice_parameter("invert", "map 1 - t instead of t", "false", {"false", "true"}));
  p.push_back(ramp_parameter("color_ramp", "colour at t = normalised concentration",
                             std::move(default_ramp)));
  p.push_back(number_parameter("height_amplitude", "object units",
                               "relief: the height map spans ± this (per unit tile or extent)",
                               0.004, 0.0, 1.0));
}

void add_turk(std::vector<ParameterInfo>& p, const std::string& prefix, double rate) {
  p.push_back(number_parameter(prefix + "rate", "1 / time unit",
                               "Turk's s: reaction speed; the wavelength scales as 1/sqrt(s)", rate,
                               1e-5, 1.0));
  if (!prefix.empty()) return;
  // β = 12 with Turk's Da, Db and s sits exactly on the Turing threshold (linear theory
  // predicts no growth there); 12.2 is the and the tests' reference.
  p.push_back(number_parameter("beta", "", "Turk's mean beta (12 is the Turing threshold)", 12.2,
                               0.0, 15.99));
  p.push_back(number_parameter("beta_jitter", "",
                               "beta is uniform in beta ± this per cell (the random seed of the "
                               "pattern)",
                               0.1, 0.0, 4.0));
  p.push_back(number_parameter("diffusion_a", "pattern units² / time unit", "Da (a: the inhibitor)",
                               0.125, 1e-6, 100.0));
  p.push_back(number_parameter("diffusion_b", "pattern units² / time unit", "Db (b: the activator)",
                               0.03125, 1e-6, 100.0));
}

PatternInfo spots_info() {
  PatternInfo info{"spots", "Turk's Turing spots (1991): s(16 - ab), s(ab - b - beta)", {}};
  add_turk(info.parameters, "", 0.0125);
  add_common(info.parameters, 120.0, 1e-5, 60000.0, "a",
             ramp({{0.0, "#efe3c8"}, {0.45, "#d9b77a"}, {0.6, "#4a2c14"}, {1.0, "#20120a"}}));
  return info;
}

PatternInfo stripes_info() {
  PatternInfo info{"stripes",
                   "Meinhardt's activator-inhibitor with saturation: s(a²/((1+κa²)b) - a + σ), "
                   "sν(a² - b)",
                   {}};
  auto& p = info.parameters;
  p.push_back(number_parameter("rate", "1 / time unit", "s: reaction speed", 0.02, 1e-5, 1.0));
  p.push_back(number_parameter("kappa", "", "activator saturation κ (stripes need it > 0)", 0.25,
                               0.0, 10.0));
  p.push_back(number_parameter("sigma", "", "basic activator production σ", 0.0, 0.0, 1.0));
  p.push_back(number_parameter("nu", "", "inhibitor decay over the activator's", 2.0, 0.01, 100.0));
  p.push_back(number_parameter("diffusion_a", "pattern units² / time unit", "Da (a: the activator)",
                               0.01, 1e-6, 100.0));
  p.push_back(number_parameter("diffusion_b", "pattern units² / time unit",
                               "Db (b: the inhibitor, faster)", 0.4, 1e-6, 100.0));
  add_common(p, 120.0, 1e-6, 20000.0, "a",
             ramp({{0.0, "#f2efe6"}, {0.45, "#e8dfc8"}, {0.55, "#2b2b2b"}, {1.0, "#111111"}}));
  return info;
}

PatternInfo gray_scott_info() {
  PatternInfo info{"gray-scott",
                   "Gray-Scott (Pearson 1993): -ab² + F(1 - a), ab² - (F + k)b; presets name "
                   "(F, k) pairs",
                   {}};
  auto& p = info.parameters;
  p.push_back(number_parameter("feed", "1 / time unit", "F: feed rate of a", 0.0367, 0.0, 0.3));
  p.push_back(number_parameter("kill", "1 / time unit", "k: removal rate of b", 0.0649, 0.0, 0.3));
  p.push_back(
      number_parameter("diffusion_a", "pattern units² / time unit", "Da", 0.2, 1e-6, 100.0));
  p.push_back(
      number_parameter("diffusion_b", "pattern units² / time unit", "Db", 0.1, 1e-6, 100.0));
  add_common(p, 200.0, 1e-6, 15000.0, "b",
             ramp({{0.0, "#0b1d33"}, {0.35, "#2d6a8a"}, {0.7, "#e8c872"}, {1.0, "#fff6dc"}}));
  return info;
}

PatternInfo cascade_info() {
  PatternInfo info{"cascade",
                   "Turk's cascade: large spots, frozen where b is high, then a finer spots stage "
                   "around them (rosettes, webs)",
                   {}};
  auto& p = info.parameters;
  add_turk(p, "", 0.005);
  add_turk(p, "second_", 0.02);
  p.push_back(number_parameter("freeze_level", "",
                               "cells whose normalised first-stage b exceeds this stay frozen", 0.5,
                               0.0, 1.0));
  p.push_back(number_parameter("frozen_t", "", "ramp position of frozen cells", 0.5, 0.0, 1.0));
  add_common(p, 160.0, 1e-5, 40000.0, "a",
             ramp({{0.0, "#e9c27a"},
                   {0.4, "#d9a04c"},
                   {0.5, "#a8642a"},
                   {0.6, "#a8642a"},
                   {0.75, "#2a1a0e"},
                   {1.0, "#120a05"}}));
  return info;
}

}  // namespace

const std::vector<PatternInfo>& systems() {
  static const std::vector<PatternInfo> table = {spots_info(), stripes_info(), gray_scott_info(),
                                                 cascade_info()};
  return table;
}

System make_system(const std::string& name, const nlohmann::json& parameters, std::uint64_t seed) {
  const PatternInfo* info = nullptr;
  std::string valid;
  for (const PatternInfo& candidate : systems()) {
    if (candidate.name == name) info = &candidate;
    valid += (valid.empty() ? "" : ", ") + candidate.name;
  }
  if (info == nullptr) {
    throw core::Error("reaction-diffusion system \"" + name + "\"",
                      "unknown; valid systems: " + valid);
  }
  // Varying values: each end is read (and range-checked) as a plain value.
  std::vector<ParameterVariation> variations;
  nlohmann::json low = parameters.is_object() ? parameters : nlohmann::json::object();
  nlohmann::json high = low;
  if (parameters.is_object()) {
    for (const auto& [key, value] : parameters.items()) {
      ParameterVariation variation;
      if (!may_vary(key) && !value.is_object()) continue;  // the reader checks it
      if (!parse_variation(key, value, variation)) continue;
      low[key] = variation.low;
      high[key] = variation.high;
      variations.push_back(std::move(variation));
    }
  }
  if (!variations.empty()) procedural::ParameterReader(*info, high, "rd");
  procedural::ParameterReader read(*info, variations.empty() ? parameters : low, "rd");
  System system;
  system.variations = variations;
  system.name = name;
  system.seed = seed;
  Reaction& r = system.first;
  if (name == "spots" || name == "cascade") {
    r.model = ReactionModel::turk;
    r.rate = read.number("rate");
    r.beta = read.number("beta");
    r.beta_jitter = read.number("beta_jitter");
    r.diffusion_a = read.number("diffusion_a");
    r.diffusion_b = read.number("diffusion_b");
    r.initial_a = r.initial_b = 4.0;
    if (name == "cascade") {
      system.cascade = true;
      system.handover.second = r;
      system.handover.second.rate = read.number("second_rate");
      system.handover.freeze_level = read.number("freeze_level");
      system.handover.frozen_t = read.number("frozen_t");
    }
  } else if (name == "stripes") {
    r.model = ReactionModel::meinhardt;
    r.rate = read.number("rate");
    r.kappa = read.number("kappa");
    r.sigma = read.number("sigma");
    r.nu = read.number("nu");
    r.diffusion_a = read.number("diffusion_a");
    r.diffusion_b = read.number("diffusion_b");
    r.initial_a = r.initial_b = 1.0;  // replaced by the steady state before perturbing
  } else {
    r.model = ReactionModel::gray_scott;
    r.feed = read.number("feed");
    r.kill = read.number("kill");
    r.diffusion_a = read.number("diffusion_a");
    r.diffusion_b = read.number("diffusion_b");
    r.initial_a = 1.0;
    r.initial_b = 0.0;
  }
  system.domain = read.number("domain");
  system.edges_per_wavelength = read.number("edges_per_wavelength");
  system.tolerance = read.number("tolerance");
  system.max_time = read.number("max_time");
  system.scheme = read.choice("scheme");
  system.dt = read.number("dt");
  system.anisotropy = read.number("anisotropy");
  system.angle = read.number("angle");
  system.direction = read.choice("direction");
  system.show = read.choice("show");
  system.invert = read.choice("invert") == "true";
  system.color_ramp = read.ramp("color_ramp");
  system.height_amplitude = read.number("height_amplitude");
  system.parameters = read.values();
  for (const ParameterVariation& variation : variations) {
    system.parameters[variation.parameter] = variation.to_json();
  }
  system.parameters["seed"] = seed;
  return system;
}

std::filesystem::path preset_directory() {
  return core::data_directory("presets/reaction-diffusion");
}

procedural::Preset load_preset(const std::string& name_or_path) {
  return procedural::load_preset(name_or_path, preset_directory());
}

}  // namespace texgen::surfaces::rd
