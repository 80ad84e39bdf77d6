// Growing a system's stages on a domain and turning the result into t in [0, 1].

#include "texgen/surfaces/reaction_diffusion/pattern.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "texgen/core/error.hpp"
#include "texgen/surfaces/reaction_diffusion/pilot_wavelength.hpp"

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

/// Each varying parameter at its value of this corner, for messages.
std::string corner_text(const System& system, const Reaction& r) {
  std::string text;
  for (const ParameterVariation& variation : system.variations) {
    const std::string& name = variation.parameter;
    const double value = reaction_parameter(r, name);
    text += (text.empty() ? " (at " : ", ") + name + " = " + std::to_string(value);
  }
  return text.empty() ? text : text + ", an end of its varying range)";
}

/// λ of one reaction of `system`: the fastest-growing mode, or Gray-Scott's pilot run.
double reaction_wavelength(const System& system, const Reaction& r, const Stability& s) {
  if (s.turing_unstable) return s.wavelength;
  if (r.model == ReactionModel::gray_scott) {
    const PilotWavelength pilot = measure_pilot_wavelength(r);
    if (!pilot.failure.empty()) {
      throw core::Error("rd:" + system.name + " parameters",
                        pilot.failure + corner_text(system, r));
    }
    return pilot.wavelength;
  }
  throw core::Error("rd:" + system.name + " parameters", s.failure + corner_text(system, r));
}

/// Turk's per-cell β from each cell's own β and jitter (the hash initial_state() uses).
void vary_beta(const std::vector<Reaction>& cells, std::uint64_t seed, std::vector<double>& beta) {
  if (cells.empty() || cells.front().model != ReactionModel::turk) return;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    beta[i] = cells[i].beta + cells[i].beta_jitter * (2.0 * unit_hash(seed, i) - 1.0);
  }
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
  return reaction_wavelength(system, system.first, s);
}

std::pair<double, double> wavelength_range(const System& system, bool second_stage) {
  const Reaction& base = second_stage ? system.handover.second : system.first;
  double lo = HUGE_VAL, hi = 0.0;
  for (const Reaction& corner : extreme_reactions(base, system.variations, second_stage)) {
    const double wavelength = reaction_wavelength(system, corner, analyse_stability(corner));
    lo = std::min(lo, wavelength);
    hi = std::max(hi, wavelength);
  }
  return {lo, hi};
}

double resolution_wavelength(const System& system) {
  double wavelength = wavelength_range(system, false).first;
  if (system.cascade) wavelength = std::min(wavelength, wavelength_range(system, true).first);
  return wavelength;
}

GrownPattern grow_pattern(const System& system, const DiffusionOperator& op,
                          const std::vector<Eigen::Vector3d>& positions, int threads,
                          core::Progress& progress, const std::vector<double>& mean_curvature,
                          double tile) {
  GrownPattern out;
  out.wavelength = predicted_wavelength(system, &out.stability);
  if (!out.stability.turing_unstable) out.pilot = measure_pilot_wavelength(system.first).to_json();
  VariationDomain domain{&positions, mean_curvature, tile};
  if (!system.variations.empty()) {
    const auto [lo, hi] = wavelength_range(system, false);
    if (system.cascade) wavelength_range(system, true);  // refuses a stable corner
    out.wavelength_range = {lo, hi};
  }
  const std::vector<Reaction> first_cells =
      cell_reactions(system.first, system.variations, domain, false);
  std::vector<double> beta;
  out.state = initial_state(system.first, system.seed, positions, op.mass.sum(), beta);
  vary_beta(first_cells, system.seed, beta);
  const StepControls controls = controls_of(system, threads);
  out.stages.push_back(
      simulate(system.first, op, beta, {}, controls, out.state, progress, first_cells));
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
    const std::vector<Reaction> second_cells =
        cell_reactions(system.handover.second, system.variations, domain, true);
    vary_beta(second_cells, system.seed + 1, second_beta);
    for (std::size_t i = 0; i < out.t.size(); ++i) {
      if (out.frozen[i] == 0) out.state.a[i] = fresh.a[i], out.state.b[i] = fresh.b[i];
    }
    out.stages.push_back(simulate(system.handover.second, op, second_beta, out.frozen, controls,
                                  out.state, progress, second_cells));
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
      {"wavelength_source", stability.turing_unstable
                                ? "linear stability: fastest-growing mode"
                                : "pilot run: spectrum peak of the pattern grown on a periodic "
                                  "grid (no growing mode to predict it)"},
      {"stages", stage_reports}};
  if (!pilot.is_null()) j["pilot"] = pilot;
  if (wavelength_range.second > 0.0) {
    j["wavelength_range"] = {wavelength_range.first, wavelength_range.second};
  }
  if (!frozen.empty()) j["frozen_cells"] = frozen_cells;
  return j;
}

}  // namespace texgen::surfaces::rd
