#pragma once
/// \file
/// A small hand-written SVG scatter plot with logarithmic axes: decade ticks and labels,
/// minor ticks, grid, labelled points and a legend. No dependency beyond the standard library.

#include <cstddef>
#include <string>
#include <vector>

namespace texgen::bench {

/// A group of points drawn in one colour, optionally joined in the order given.
struct PlotSeries {
  std::string name;   ///< legend text
  std::string color;  ///< any SVG colour, e.g. "#1f77b4"
  bool connect = false;
};

/// One marker; `x` and `y` > 0 (log axes).
struct PlotPoint {
  double x = 1.0;
  double y = 1.0;
  std::string label;       ///< drawn beside the marker ("" = none)
  std::size_t series = 0;  ///< index into LogLogPlot::series
};

/// Everything the plot shows.
struct LogLogPlot {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<PlotSeries> series;
  std::vector<PlotPoint> points;
  int width = 800;   ///< pixels
  int height = 560;  ///< pixels
};

/// The plot as a standalone SVG document. Axis ranges are the points' ranges widened to
/// whole decades. Throws std::invalid_argument for a point with x <= 0 or y <= 0, or a
/// series index out of range.
std::string render_svg(const LogLogPlot& plot);

}  // namespace texgen::bench
