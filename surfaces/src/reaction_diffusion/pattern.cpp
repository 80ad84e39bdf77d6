// Growing a system's stages on a domain and turning the result into t in [0, 1].

#include "texgen/surfaces/reaction_diffusion/pattern.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "texgen/core/error.hpp"

namespace texgen::surfaces::rd {
namespace {

/// `values` mapped linearly from [min, max] onto [0, 1] (all 0.5 when flat).
std::vector<float> normalised(const std::vector<double>& values) {
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const double range = *hi - *lo;
  std::vector<float> t(values.size(), 0.5f);
  if (range > 0.0 && std::isfinite(range)) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      t[i] = static_cast<float>(std::clamp((values[i] - *lo) / range, 0.0, 1.0));
    }
  }
  return t;
}

StepControls controls_of(const System& system, int threads) {
  StepControls c;
  c.scheme = system.scheme;
  c.dt = system.dt;
  c.tolerance = system.tolerance;
  c.max_time = system.max_time;
  c.threads = threads;
  return c;
}

}  // namespace

double predicted_wavelength(const System& system, Stability* stability) {
  const Stability s = analyse_stability(system.first);
  if (stability != nullptr) *stability = s;
  if (s.turing_unstable) return s.wavelength;
  const Reaction& r = system.first;
  if (r.model == ReactionModel::gray_scott) {
    return 4.0 * std::numbers::pi * std::sqrt(r.diffusion_b / (r.feed + r.kill));
  }
  throw core::Error("rd:" + system.name + " parameters", s.failure);
}

double resolution_wavelength(const System& system) {
  double wavelength = predicted_wavelength(system);
  if (system.cascade) {
    System second = system;
    second.first = system.handover.second;
    second.cascade = false;
    wavelength = std::min(wavelength, predicted_wavelength(second));
  }
  return wavelength;
}

GrownPattern grow_pattern(const System& system, const DiffusionOperator& op,
                          const std::vector<Eigen::Vector3d>& positions, int threads,
                          core::Progress& progress) {
  GrownPattern out;
  out.wavelength = predicted_wavelength(system, &out.stability);
  std::vector<double> beta;
  out.state = initial_state(system.first, system.seed, positions, op.mass.sum(), beta);
  const StepControls controls = controls_of(system, threads);
  out.stages.push_back(simulate(system.first, op, beta, {}, controls, out.state, progress));
  const std::vector<double>& first_shown = system.show == "a" ? out.state.a : out.state.b;
  out.t = normalised(first_shown);
  if (system.cascade) {
    // Turk's hand-over: the first pattern's high cells keep their a and b; the rest grows
    // the finer second stage against them.
    out.frozen.assign(out.t.size(), 0);
    for (std::size_t i = 0; i < out.t.size(); ++i) {
      out.frozen[i] = static_cast<double>(out.t[i]) > system.handover.freeze_level ? 1 : 0;
    }
    std::vector<double> second_beta;
    const Concentrations fresh = initial_state(system.handover.second, system.seed + 1, positions,
                                               op.mass.sum(), second_beta);
    for (std::size_t i = 0; i < out.t.size(); ++i) {
      if (out.frozen[i] == 0) out.state.a[i] = fresh.a[i], out.state.b[i] = fresh.b[i];
    }
    out.stages.push_back(simulate(system.handover.second, op, second_beta, out.frozen, controls,
                                  out.state, progress));
    const std::vector<double>& shown = system.show == "a" ? out.state.a : out.state.b;
    std::vector<double> free_values;
    for (std::size_t i = 0; i < shown.size(); ++i) {
      if (out.frozen[i] == 0) free_values.push_back(shown[i]);
    }
    const std::vector<float> free_t = normalised(free_values);
    for (std::size_t i = 0, k = 0; i < shown.size(); ++i) {
      // Frozen cells show at frozen_t; the free ones span [0, 1].
      out.t[i] = out.frozen[i] != 0 ? static_cast<float>(system.handover.frozen_t) : free_t[k++];
    }
  }
  if (system.invert) {
    for (float& t : out.t) t = 1.0f - t;
  }
  return out;
}

nlohmann::json GrownPattern::to_json() const {
  nlohmann::json stage_reports = nlohmann::json::array();
  for (const StepReport& stage : stages) stage_reports.push_back(stage.to_json());
  std::size_t frozen_cells = 0;
  for (std::uint8_t f : frozen) frozen_cells += f;
  nlohmann::json j = {
      {"stability", stability.to_json()},
      {"wavelength", wavelength},
      {"wavelength_source", stability.turing_unstable ? "linear stability: fastest-growing mode"
                                                      : "Gray-Scott estimate: 4π·sqrt(Db/(F+k))"},
      {"stages", stage_reports}};
  if (!frozen.empty()) j["frozen_cells"] = frozen_cells;
  return j;
}

}  // namespace texgen::surfaces::rd
