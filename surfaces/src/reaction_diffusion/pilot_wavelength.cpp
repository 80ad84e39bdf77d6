// The pilot run that measures a Gray-Scott pattern's wavelength: grow, then find the peak of
// the radially averaged power spectrum.

#include "texgen/surfaces/reaction_diffusion/pilot_wavelength.hpp"

#include <cmath>
#include <complex>
#include <map>
#include <mutex>
#include <numbers>
#include <tuple>
#include <vector>

#include "texgen/surfaces/reaction_diffusion/grid.hpp"
#include "texgen/surfaces/reaction_diffusion/simulate.hpp"

namespace texgen::surfaces::rd {
namespace {

constexpr int kCells = 64;
constexpr double kCellsPerEstimate = 8.0;
constexpr double kPilotTime = 6000.0;
constexpr std::uint64_t kPilotSeed = 0x9117;

/// Power of the 2D DFT of `values` (n × n, mean removed), summed over rings of integer
/// |k| (cycles per domain); ring 0 left empty.
std::vector<double> ring_power(const std::vector<double>& values, int n) {
  double mean = 0.0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  std::vector<std::complex<double>> twiddle(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k)
    twiddle[static_cast<std::size_t>(k)] = std::polar(1.0, -2.0 * std::numbers::pi * k / n);
  // Rows, then columns: O(n³).
  std::vector<std::complex<double>> rows(values.size()), full(values.size());
  for (int j = 0; j < n; ++j) {
    for (int k = 0; k < n; ++k) {
      std::complex<double> sum = 0.0;
      for (int i = 0; i < n; ++i) {
        sum += (values[static_cast<std::size_t>(j * n + i)] - mean) *
               twiddle[static_cast<std::size_t>((i * k) % n)];
      }
      rows[static_cast<std::size_t>(j * n + k)] = sum;
    }
  }
  for (int kx = 0; kx < n; ++kx) {
    for (int ky = 0; ky < n; ++ky) {
      std::complex<double> sum = 0.0;
      for (int j = 0; j < n; ++j) {
        sum += rows[static_cast<std::size_t>(j * n + kx)] *
               twiddle[static_cast<std::size_t>((j * ky) % n)];
      }
      full[static_cast<std::size_t>(ky * n + kx)] = sum;
    }
  }
  std::vector<double> rings(static_cast<std::size_t>(n / 2 + 1), 0.0);
  for (int ky = 0; ky < n; ++ky) {
    for (int kx = 0; kx < n; ++kx) {
      const int fx = kx <= n / 2 ? kx : kx - n, fy = ky <= n / 2 ? ky : ky - n;
      const auto ring = static_cast<std::size_t>(std::lround(std::hypot(fx, fy)));
      if (ring == 0 || ring >= rings.size()) continue;
      rings[ring] += std::norm(full[static_cast<std::size_t>(ky * n + kx)]);
    }
  }
  return rings;
}

PilotWavelength run_pilot(const Reaction& reaction) {
  PilotWavelength out;
  out.estimate = 4.0 * std::numbers::pi *
                 std::sqrt(reaction.diffusion_b / std::max(reaction.feed + reaction.kill, 1e-9));
  out.cells = kCells;
  out.domain = kCells * out.estimate / kCellsPerEstimate;
  const double h = out.domain / kCells;
  const DiffusionOperator op = periodic_grid_operator(kCells, h);
  std::vector<Eigen::Vector3d> positions(static_cast<std::size_t>(kCells) * kCells);
  for (int j = 0; j < kCells; ++j)
    for (int i = 0; i < kCells; ++i)
      positions[static_cast<std::size_t>(j * kCells + i)] = {(i + 0.5) * h, (j + 0.5) * h, 0.0};
  std::vector<double> beta;
  Concentrations state =
      initial_state(reaction, kPilotSeed, positions, out.domain * out.domain, beta);
  StepControls controls;
  controls.max_time = kPilotTime;
  controls.tolerance = 1e-7;
  controls.threads = 1;
  controls.scheme = "explicit";
  const StepReport report =
      simulate(reaction, op, beta, {}, controls, state, core::Progress::silent());
  out.time = report.time;
  double mean = 0.0, square = 0.0;
  for (double b : state.b) mean += b, square += b * b;
  mean /= static_cast<double>(state.b.size());
  out.contrast =
      std::sqrt(std::max(0.0, square / static_cast<double>(state.b.size()) - mean * mean));
  if (!(out.contrast > 1e-3)) {
    out.failure = "the seeded start decays to a uniform state (b's spread " +
                  std::to_string(out.contrast) + " after " + std::to_string(report.time) +
                  " time units): these feed and kill rates grow no pattern";
    return out;
  }
  const std::vector<double> rings = ring_power(state.b, kCells);
  std::size_t peak = 1;
  for (std::size_t k = 1; k < rings.size(); ++k) {
    if (rings[k] > rings[peak]) peak = k;
  }
  // The peak's centroid over its neighbours: a frequency between whole cycles per domain.
  double weight = 0.0, moment = 0.0;
  for (std::size_t k = peak > 1 ? peak - 1 : 1; k <= std::min(peak + 1, rings.size() - 1); ++k) {
    weight += rings[k];
    moment += rings[k] * static_cast<double>(k);
  }
  out.wavelength = out.domain / (moment / weight);
  return out;
}

}  // namespace

PilotWavelength measure_pilot_wavelength(const Reaction& reaction) {
  using Key = std::tuple<int, double, double, double, double, double, double, double, double>;
  static std::mutex mutex;
  static std::map<Key, PilotWavelength> memo;
  const Key key{static_cast<int>(reaction.model),
                reaction.feed,
                reaction.kill,
                reaction.diffusion_a,
                reaction.diffusion_b,
                reaction.rate,
                reaction.beta,
                reaction.kappa,
                reaction.nu};
  {
    const std::lock_guard lock(mutex);
    if (const auto found = memo.find(key); found != memo.end()) return found->second;
  }
  PilotWavelength measured = run_pilot(reaction);
  const std::lock_guard lock(mutex);
  return memo.emplace(key, std::move(measured)).first->second;
}

nlohmann::json PilotWavelength::to_json() const {
  nlohmann::json j = {{"wavelength", wavelength}, {"estimate", estimate}, {"cells", cells},
                      {"domain", domain},         {"time", time},         {"contrast", contrast}};
  if (!failure.empty()) j["failure"] = failure;
  return j;
}

}  // namespace texgen::surfaces::rd
