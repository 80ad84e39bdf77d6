#pragma once
/// \file
/// Two-species reaction-diffusion systems, da/dt = f(a, b) + Da ∇²a, db/dt = g(a, b) + Db ∇²b,
/// in pattern units (lengths) and time units of the model:
/// - "spots": Turk 1991, f = s(16 - ab), g = s(ab - b - β), β = beta ± beta_jitter per cell;
/// - "stripes": Gierer-Meinhardt activator-inhibitor with saturation (Meinhardt 1982),
///   f = s(a² / ((1 + κa²) b) - a + σ), g = s·ν(a² - b) (b, the inhibitor, diffuses faster);
/// - "gray-scott": Pearson 1993, f = -ab² + F(1 - a), g = ab² - (F + k)b;
/// - "cascade": Turk's cascade, a "spots" system whose pattern is frozen where b is high
///   (the hand-over), then a second stage at a finer scale around it (rosettes, webs).
/// Their parameters are declared (name, unit, range, default) as the solid patterns' are.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "texgen/procedural/color_ramp.hpp"
#include "texgen/procedural/parameters.hpp"
#include "texgen/procedural/presets.hpp"
#include "texgen/surfaces/reaction_diffusion/variation.hpp"

namespace texgen::surfaces::rd {

/// The reaction terms a system uses.
enum class ReactionModel { turk, meinhardt, gray_scott };

/// One stage's reaction and diffusion: what the time stepper integrates.
struct Reaction {
  ReactionModel model = ReactionModel::turk;
  double diffusion_a = 0.125;    ///< Da, pattern units² per time unit
  double diffusion_b = 0.03125;  ///< Db, pattern units² per time unit
  double rate = 0.0125;          ///< s (Turk, Meinhardt): reaction speed, 1 / time unit
  double beta = 12.0;            ///< Turk: mean β
  double beta_jitter = 0.1;      ///< Turk: β is uniform in beta ± beta_jitter per cell
  double kappa = 0.0;            ///< Meinhardt: activator saturation κ
  double sigma = 0.0;            ///< Meinhardt: basic activator production σ
  double nu = 2.0;               ///< Meinhardt: inhibitor decay relative to the activator's
  double feed = 0.0367;          ///< Gray-Scott: F, 1 / time unit
  double kill = 0.0649;          ///< Gray-Scott: k, 1 / time unit
  double initial_a = 4.0;        ///< a everywhere at t = 0 (before the model's perturbation)
  double initial_b = 4.0;        ///< b everywhere at t = 0
};

/// Reaction rates (f, g) at (a, b) with this cell's β (Turk; ignored by other models).
/// Pure and inlinable: the time stepper calls it per cell.
inline void react(const Reaction& r, double beta, double a, double b, double& fa, double& fb) {
  switch (r.model) {
    case ReactionModel::turk:
      fa = r.rate * (16.0 - a * b);
      fb = r.rate * (a * b - b - beta);
      return;
    case ReactionModel::meinhardt: {
      const double a2 = a * a;
      fa = r.rate * (a2 / ((1.0 + r.kappa * a2) * b) - a + r.sigma);
      fb = r.rate * r.nu * (a2 - b);
      return;
    }
    case ReactionModel::gray_scott: {
      const double ab2 = a * b * b;
      fa = -ab2 + r.feed * (1.0 - a);
      fb = ab2 - (r.feed + r.kill) * b;
      return;
    }
  }
  fa = fb = 0.0;
}

/// Turk's hand-over between the stages of a cascade.
struct Cascade {
  Reaction second;            ///< the finer stage
  double freeze_level = 0.5;  ///< cells whose normalised stage-1 b exceeds this stay frozen
  double frozen_t = 0.5;      ///< ramp position (and height) of the frozen cells
};

/// A system ready to simulate: its stages, scale, look and stepping controls.
struct System {
  std::string name;      ///< "spots", "stripes", "gray-scott", "cascade"
  Reaction first;        ///< the (first) stage
  bool cascade = false;  ///< when true, `handover` runs after `first`
  Cascade handover;
  /// Pattern units across one texture tile (2D) or across the mesh's largest extent.
  double domain = 120.0;
  std::uint64_t seed = 0;              ///< perturbation seed
  double edges_per_wavelength = 10.0;  ///< simulation resolution, cells/edges per λ
  double tolerance = 1e-6;             ///< steady state: max |da/dt|, |db/dt| below this × scale
  double max_time = 100000.0;          ///< time units simulated at most per stage
  std::string scheme = "auto";         ///< "auto", "explicit" or "imex"
  double dt = 0.0;                     ///< time step, 0 = chosen from the stability limits
  /// Diffusivity along the direction field (meshes) or along `angle` (2D) over across it
  /// (both species), >= 1; 1 = isotropic.
  double anisotropy = 1.0;
  /// 2D, with anisotropy > 1: the direction the pattern stretches along, degrees
  /// counter-clockwise from the tile's x axis.
  double angle = 0.0;
  /// Meshes, with anisotropy > 1: "x", "y", "z" (that object axis projected onto the
  /// surface) or "curvature" (the least principal curvature direction).
  std::string direction = "y";
  /// Which species shows: "a" or "b" (default: the one with the pattern's peaks, b).
  std::string show = "b";
  bool invert = false;  ///< t = 1 - t before the ramp and the height
  procedural::ColorRamp color_ramp{{{0.0f, glm::vec3(0.9f)}, {1.0f, glm::vec3(0.1f)}}};
  double height_amplitude = 0.01;  ///< object units of relief per tile / per mesh extent
  /// Reaction parameters varying over the domain (variation.hpp); `first` (and the cascade's
  /// second stage) hold their `low` values.
  std::vector<ParameterVariation> variations;
  nlohmann::json parameters;  ///< every effective parameter, for the manifest
};

/// Every system and its parameters, in a stable order ("spots", "stripes", "gray-scott",
/// "cascade").
const std::vector<procedural::PatternInfo>& systems();

/// Builds system `name` from `parameters` (a JSON object; missing keys take defaults) and
/// `seed`. A reaction parameter may be given as a varying value (variation.hpp). Throws
/// core::Error for an unknown system (listing the valid ones), an unknown key (listing the
/// valid keys), a wrong type, an out-of-range value (stating the range; both ends of a
/// varying one are checked) or a malformed variation.
System make_system(const std::string& name, const nlohmann::json& parameters, std::uint64_t seed);

/// Folder of the shipped reaction-diffusion presets:
/// core::data_directory("presets/reaction-diffusion") (from surfaces/presets/reaction-diffusion).
std::filesystem::path preset_directory();

/// Loads a preset by path or shipped name (see procedural::load_preset).
procedural::Preset load_preset(const std::string& name_or_path);

}  // namespace texgen::surfaces::rd
