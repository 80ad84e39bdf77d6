#pragma once
/// \file
/// `texgen bench rd --chart`: error against wall time of Turk's spots on a periodic square,
/// explicit at 4..20 cells per wavelength and IMEX at several time steps, each against a fine
/// explicit reference (40 cells per wavelength). The error is the relative L2 difference of a
/// at a fixed time T, when the pattern has its full amplitude but the spots have not begun
/// to drift (the reference sampled at each run's cell centres by periodic bilinear
/// interpolation, over the reference's RMS deviation from its mean). The initial perturbation
/// (Turk's β) is a smooth periodic function of position, the same on every grid, so the runs
/// converge to one pattern as they are refined.

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "svg_plot.hpp"

namespace texgen::bench {

/// One run of the chart.
struct RdChartRow {
  std::string series;  ///< "explicit" or "imex"
  double edges_per_wavelength = 0.0;
  double dt = 0.0;  ///< time units
  long steps = 0;
  double seconds = 0.0;  ///< simulate()'s wall time (1 thread)
  double error = 0.0;    ///< relative L2 of a at T against the reference
};

/// The chart's setup and rows.
struct RdChart {
  double wavelength = 0.0;       ///< predicted λ, pattern units
  double domain = 0.0;           ///< square edge, pattern units
  double time = 0.0;             ///< T, time units
  double reference_edges = 0.0;  ///< the reference's cells per λ
  double reference_seconds = 0.0;
  double reference_mean = 0.0;       ///< mean of the reference's a at T
  double reference_amplitude = 0.0;  ///< RMS deviation of the reference's a from its mean
  std::vector<RdChartRow> rows;
};

/// Runs the chart (quick: a smaller domain, a shorter T and fewer runs); `after_run` after
/// each run (may be empty).
RdChart run_rd_chart(bool quick, const std::function<void()>& after_run);

/// How many runs run_rd_chart() makes (for progress), the reference included.
std::size_t rd_chart_runs(bool quick);

/// The chart as a log-log plot: error against seconds, one series per scheme.
LogLogPlot chart_plot(const RdChart& chart);

nlohmann::json to_json(const RdChart& chart);

}  // namespace texgen::bench
