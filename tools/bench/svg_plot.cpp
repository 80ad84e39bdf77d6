#include "svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace texgen::bench {
namespace {

/// Plot-area margins in pixels: room for tick labels, axis labels and the title.
constexpr double kLeft = 90.0, kRight = 30.0, kTop = 50.0, kBottom = 70.0;

/// A log10 axis spanning whole decades [lo, hi] mapped onto pixels [p0, p1].
struct LogAxis {
  int lo = 0, hi = 1;
  double p0 = 0.0, p1 = 1.0;
  double map(double v) const {
    return p0 + (std::log10(v) - lo) / static_cast<double>(hi - lo) * (p1 - p0);
  }
};

LogAxis decade_axis(double min_value, double max_value, double p0, double p1) {
  LogAxis axis;
  axis.lo = static_cast<int>(std::floor(std::log10(min_value)));
  axis.hi = static_cast<int>(std::ceil(std::log10(max_value)));
  if (axis.hi <= axis.lo) axis.hi = axis.lo + 1;
  axis.p0 = p0;
  axis.p1 = p1;
  return axis;
}

/// "0.0001" .. "10000" as plain decimals, "1e-5", "1e6" beyond.
std::string decade_label(int exponent) {
  char text[32];
  if (exponent >= -4 && exponent <= 4) {
    std::snprintf(text, sizeof text, "%.*f", exponent < 0 ? -exponent : 0,
                  std::pow(10.0, exponent));
  } else {
    std::snprintf(text, sizeof text, "1e%d", exponent);
  }
  return text;
}

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

void validate(const LogLogPlot& plot) {
  for (const PlotPoint& p : plot.points) {
    if (!(p.x > 0.0) || !(p.y > 0.0)) {
      throw std::invalid_argument("log-log plot point '" + p.label + "' must have x > 0 and y > 0");
    }
    if (p.series >= plot.series.size()) {
      throw std::invalid_argument("log-log plot point '" + p.label + "' names series " +
                                  std::to_string(p.series) + " of " +
                                  std::to_string(plot.series.size()));
    }
  }
}

/// Decade and minor (2..9) ticks, grid lines and decade labels of one axis.
void draw_axis_ticks(std::ostringstream& svg, const LogAxis& axis, bool horizontal, double x0,
                     double y0, double x1, double y1) {
  for (int e = axis.lo; e <= axis.hi; ++e) {
    for (int m = 1; m <= 9; ++m) {
      const double v = m * std::pow(10.0, e);
      if (e == axis.hi && m > 1) break;
      const double p = axis.map(v);
      const bool major = m == 1;
      const double tick = major ? 7.0 : 4.0;
      const char* grid = major ? "#d0d0d0" : "#eeeeee";
      if (horizontal) {
        svg << "<line x1='" << num(p) << "' y1='" << num(y0) << "' x2='" << num(p) << "' y2='"
            << num(y1) << "' stroke='" << grid << "'/>\n";
        svg << "<line x1='" << num(p) << "' y1='" << num(y0) << "' x2='" << num(p) << "' y2='"
            << num(y0 + tick) << "' stroke='black'/>\n";
        if (major) {
          svg << "<text x='" << num(p) << "' y='" << num(y0 + 22) << "' text-anchor='middle'>"
              << decade_label(e) << "</text>\n";
        }
      } else {
        svg << "<line x1='" << num(x0) << "' y1='" << num(p) << "' x2='" << num(x1) << "' y2='"
            << num(p) << "' stroke='" << grid << "'/>\n";
        svg << "<line x1='" << num(x0 - tick) << "' y1='" << num(p) << "' x2='" << num(x0)
            << "' y2='" << num(p) << "' stroke='black'/>\n";
        if (major) {
          svg << "<text x='" << num(x0 - 10) << "' y='" << num(p + 4) << "' text-anchor='end'>"
              << decade_label(e) << "</text>\n";
        }
      }
    }
  }
}

}  // namespace

std::string render_svg(const LogLogPlot& plot) {
  validate(plot);
  double min_x = std::numeric_limits<double>::max(), max_x = 0.0;
  double min_y = std::numeric_limits<double>::max(), max_y = 0.0;
  for (const PlotPoint& p : plot.points) {
    min_x = std::min(min_x, p.x);
    max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y);
    max_y = std::max(max_y, p.y);
  }
  if (plot.points.empty()) min_x = min_y = max_x = max_y = 1.0;

  const double left = kLeft, right = plot.width - kRight;
  const double top = kTop, bottom = plot.height - kBottom;
  const LogAxis x_axis = decade_axis(min_x, max_x, left, right);
  const LogAxis y_axis = decade_axis(min_y, max_y, bottom, top);

  std::ostringstream svg;
  svg << "<?xml version='1.0' encoding='UTF-8'?>\n"
      << "<svg xmlns='http://www.w3.org/2000/svg' width='" << plot.width << "' height='"
      << plot.height << "' viewBox='0 0 " << plot.width << ' ' << plot.height
      << "' font-family='sans-serif' font-size='13'>\n"
      << "<rect width='100%' height='100%' fill='white'/>\n";
  svg << "<text x='" << num(plot.width / 2.0) << "' y='28' text-anchor='middle' "
      << "font-size='16' font-weight='bold'>" << escape(plot.title) << "</text>\n";

  draw_axis_ticks(svg, x_axis, true, left, bottom, right, top);
  draw_axis_ticks(svg, y_axis, false, left, bottom, right, top);
  svg << "<rect x='" << num(left) << "' y='" << num(top) << "' width='" << num(right - left)
      << "' height='" << num(bottom - top) << "' fill='none' stroke='black'/>\n";
  svg << "<text x='" << num((left + right) / 2) << "' y='" << num(plot.height - 22.0)
      << "' text-anchor='middle'>" << escape(plot.x_label) << "</text>\n";
  svg << "<text transform='translate(24 " << num((top + bottom) / 2)
      << ") rotate(-90)' text-anchor='middle'>" << escape(plot.y_label) << "</text>\n";

  for (std::size_t s = 0; s < plot.series.size(); ++s) {
    if (!plot.series[s].connect) continue;
    std::string path;
    for (const PlotPoint& p : plot.points) {
      if (p.series != s) continue;
      path += (path.empty() ? "M" : " L") + num(x_axis.map(p.x)) + ' ' + num(y_axis.map(p.y));
    }
    svg << "<path d='" << path << "' fill='none' stroke='" << plot.series[s].color
        << "' stroke-width='1.5' stroke-dasharray='5 3'/>\n";
  }
  for (const PlotPoint& p : plot.points) {
    const double px = x_axis.map(p.x), py = y_axis.map(p.y);
    svg << "<circle cx='" << num(px) << "' cy='" << num(py) << "' r='5' fill='"
        << plot.series[p.series].color << "' stroke='black' stroke-width='0.8'/>\n";
    if (!p.label.empty()) {
      svg << "<text x='" << num(px + 8) << "' y='" << num(py - 7) << "' font-size='12'>"
          << escape(p.label) << "</text>\n";
    }
  }

  // Legend: top-right inside the plot area.
  std::size_t longest = 0;
  for (const PlotSeries& s : plot.series) longest = std::max(longest, s.name.size());
  const double legend_width = 40.0 + 7.0 * static_cast<double>(longest), row = 20.0;
  const double lx = right - legend_width - 10.0, ly = top + 10.0;
  svg << "<rect x='" << num(lx) << "' y='" << num(ly) << "' width='" << num(legend_width)
      << "' height='" << num(row * static_cast<double>(plot.series.size()) + 10.0)
      << "' fill='white' fill-opacity='0.9' stroke='#888'/>\n";
  for (std::size_t s = 0; s < plot.series.size(); ++s) {
    const double y = ly + 15.0 + row * static_cast<double>(s);
    svg << "<circle cx='" << num(lx + 14) << "' cy='" << num(y) << "' r='5' fill='"
        << plot.series[s].color << "' stroke='black' stroke-width='0.8'/>\n";
    svg << "<text x='" << num(lx + 26) << "' y='" << num(y + 4) << "'>"
        << escape(plot.series[s].name) << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace texgen::bench
