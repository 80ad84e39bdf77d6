#include "rd_accuracy_chart.hpp"

#include <cmath>
#include <numbers>

#include "texgen/core/progress.hpp"
#include "texgen/surfaces/reaction_diffusion/grid.hpp"

namespace texgen::bench {
namespace {

using surfaces::rd::Concentrations;

struct ChartSetup {
  double wavelengths = 6.0;  ///< domain edge in λ
  double time = 5000.0;
  std::vector<double> explicit_edges;
  double imex_edges = 10.0;
  std::vector<double> imex_dt;
  double reference_edges = 40.0;
};

ChartSetup chart_setup(bool quick) {
  // T = 1500: the pattern has grown to its full amplitude (the reference's RMS deviation of
  // a is 1.12 then, 1.22 at t = 5000) while the spots have not yet begun their slow drift,
  // whose end positions any perturbation changes (at t = 5000 even 20 cells/λ are 0.5 off).
  if (quick) return {4.0, 1500.0, {4.0, 8.0, 16.0}, 10.0, {1.0, 4.0}, 24.0};
  return {
      6.0, 1500.0, {4.0, 5.0, 6.0, 8.0, 10.0, 12.0, 16.0, 20.0}, 10.0, {0.5, 1.0, 2.0, 4.0, 8.0},
      40.0};
}

/// A smooth periodic function on [0, domain)², |g| ≤ 1: a few Fourier modes around the
/// pattern's wavenumber with fixed amplitudes and phases.
double smooth_noise(double x, double y, double domain, double wavelengths) {
  double sum = 0.0, norm = 0.0;
  for (int m = 0; m < 12; ++m) {
    const double u = surfaces::rd::unit_hash(77, 4 * m), v = surfaces::rd::unit_hash(77, 4 * m + 1);
    const double angle = 2.0 * std::numbers::pi * u;
    const double radius = wavelengths * (0.5 + v);  // cycles across the domain
    const double p = std::round(radius * std::cos(angle)), q = std::round(radius * std::sin(angle));
    const double phase = 2.0 * std::numbers::pi * surfaces::rd::unit_hash(77, 4 * m + 2);
    const double amplitude = 0.5 + surfaces::rd::unit_hash(77, 4 * m + 3);
    sum += amplitude * std::cos(2.0 * std::numbers::pi * (p * x + q * y) / domain + phase);
    norm += amplitude;
  }
  return sum / norm;
}

/// a on an n × n grid after simulating to T.
struct GridRun {
  int n = 0;
  std::vector<double> a;
  surfaces::rd::StepReport report;
};

GridRun run_grid(const ChartSetup& setup, double wavelength, double edges,
                 const std::string& scheme, double dt) {
  const surfaces::rd::System system = surfaces::rd::make_system("spots", {}, 1);
  const surfaces::rd::Reaction& r = system.first;
  const double domain = setup.wavelengths * wavelength;
  GridRun run;
  run.n = static_cast<int>(std::lround(setup.wavelengths * edges));
  const double h = domain / run.n;
  const surfaces::rd::DiffusionOperator op = surfaces::rd::periodic_grid_operator(run.n, h);
  const std::size_t cells = static_cast<std::size_t>(run.n) * run.n;
  std::vector<double> beta(cells);
  for (int j = 0; j < run.n; ++j) {
    for (int i = 0; i < run.n; ++i) {
      beta[static_cast<std::size_t>(j) * run.n + i] =
          r.beta +
          r.beta_jitter * smooth_noise((i + 0.5) * h, (j + 0.5) * h, domain, setup.wavelengths);
    }
  }
  Concentrations state{std::vector<double>(cells, r.initial_a),
                       std::vector<double>(cells, r.initial_b)};
  surfaces::rd::StepControls controls;
  controls.scheme = scheme;
  controls.dt = dt;
  controls.tolerance = 0.0;  // never "steady": every run reaches T
  controls.max_time = setup.time;
  controls.threads = 1;
  run.report = surfaces::rd::simulate(r, op, beta, {}, controls, state, core::Progress::silent());
  run.a = std::move(state.a);
  return run;
}

/// Periodic bilinear interpolation of `grid` (cell centres at (i + 0.5)·h) at (x, y).
double sample(const GridRun& grid, double x, double y, double domain) {
  const int n = grid.n;
  const double gx = x / domain * n - 0.5, gy = y / domain * n - 0.5;
  const double fx = std::floor(gx), fy = std::floor(gy);
  const double tx = gx - fx, ty = gy - fy;
  auto at = [&](double i, double j) {
    const int ii = ((static_cast<int>(i) % n) + n) % n, jj = ((static_cast<int>(j) % n) + n) % n;
    return grid.a[static_cast<std::size_t>(jj) * n + ii];
  };
  return (1 - ty) * ((1 - tx) * at(fx, fy) + tx * at(fx + 1, fy)) +
         ty * ((1 - tx) * at(fx, fy + 1) + tx * at(fx + 1, fy + 1));
}

/// RMS deviation of a from its mean: the pattern's amplitude.
double spread(const GridRun& run) {
  double mean = 0.0;
  for (const double v : run.a) mean += v;
  mean /= static_cast<double>(run.a.size());
  double sum = 0.0;
  for (const double v : run.a) sum += (v - mean) * (v - mean);
  return std::sqrt(sum / static_cast<double>(run.a.size()));
}

double relative_error(const GridRun& run, const GridRun& reference, double domain) {
  const double amplitude = spread(reference);
  const double h = domain / run.n;
  double sum = 0.0;
  for (int j = 0; j < run.n; ++j) {
    for (int i = 0; i < run.n; ++i) {
      const double d = run.a[static_cast<std::size_t>(j) * run.n + i] -
                       sample(reference, (i + 0.5) * h, (j + 0.5) * h, domain);
      sum += d * d;
    }
  }
  return std::sqrt(sum / (static_cast<double>(run.n) * run.n)) / amplitude;
}

}  // namespace

std::size_t rd_chart_runs(bool quick) {
  const ChartSetup setup = chart_setup(quick);
  return 1 + setup.explicit_edges.size() + setup.imex_dt.size();
}

RdChart run_rd_chart(bool quick, const std::function<void()>& after_run) {
  const ChartSetup setup = chart_setup(quick);
  const surfaces::rd::System system = surfaces::rd::make_system("spots", {}, 1);
  RdChart chart;
  chart.wavelength = surfaces::rd::predicted_wavelength(system);
  chart.domain = setup.wavelengths * chart.wavelength;
  chart.time = setup.time;
  chart.reference_edges = setup.reference_edges;
  auto tick = [&] {
    if (after_run) after_run();
  };
  const GridRun reference =
      run_grid(setup, chart.wavelength, setup.reference_edges, "explicit", 0.0);
  chart.reference_seconds = reference.report.seconds;
  chart.reference_amplitude = spread(reference);
  {
    double mean = 0.0;
    for (const double v : reference.a) mean += v;
    chart.reference_mean = mean / static_cast<double>(reference.a.size());
  }
  tick();
  auto add = [&](const std::string& series, double edges, double dt) {
    const GridRun run = run_grid(setup, chart.wavelength, edges, series, dt);
    chart.rows.push_back({series, edges, run.report.dt, run.report.steps, run.report.seconds,
                          relative_error(run, reference, chart.domain)});
    tick();
  };
  for (const double edges : setup.explicit_edges) add("explicit", edges, 0.0);
  for (const double dt : setup.imex_dt) add("imex", setup.imex_edges, dt);
  return chart;
}

LogLogPlot chart_plot(const RdChart& chart) {
  LogLogPlot plot;
  char title[256];
  std::snprintf(title, sizeof title,
                "Turk spots, %.0f x %.0f periodic square: relative L2 error of a at t = %.0f vs "
                "%.0f cells/λ explicit",
                chart.domain, chart.domain, chart.time, chart.reference_edges);
  plot.title = title;
  plot.x_label = "wall time to t = T, 1 thread (s)";
  plot.y_label = "relative L2 error of a";
  plot.series = {{"explicit, 4..20 cells per wavelength (largest stable dt)", "#1f77b4", true},
                 {"IMEX, 10 cells per wavelength, dt 0.5..8", "#d62728", true}};
  for (const RdChartRow& row : chart.rows) {
    char label[64];
    if (row.series == "explicit") {
      std::snprintf(label, sizeof label, "%g/λ", row.edges_per_wavelength);
    } else {
      std::snprintf(label, sizeof label, "dt %g", row.dt);
    }
    plot.points.push_back({std::max(row.seconds, 1e-6), std::max(row.error, 1e-12), label,
                           row.series == "explicit" ? 0u : 1u});
  }
  return plot;
}

nlohmann::json to_json(const RdChart& chart) {
  nlohmann::json rows = nlohmann::json::array();
  for (const RdChartRow& row : chart.rows) {
    rows.push_back({{"series", row.series},
                    {"edges_per_wavelength", row.edges_per_wavelength},
                    {"dt", row.dt},
                    {"steps", row.steps},
                    {"seconds", row.seconds},
                    {"error", row.error}});
  }
  return {{"error_measure",
           "relative L2 of a at t = time: RMS of (a - reference a sampled at the cell centres) "
           "over the reference's RMS deviation from its mean"},
          {"wavelength", chart.wavelength},
          {"domain", chart.domain},
          {"time", chart.time},
          {"reference_edges_per_wavelength", chart.reference_edges},
          {"reference_seconds", chart.reference_seconds},
          {"reference_mean_a", chart.reference_mean},
          {"reference_rms_deviation_a", chart.reference_amplitude},
          {"rows", rows}};
}

}  // namespace texgen::bench
