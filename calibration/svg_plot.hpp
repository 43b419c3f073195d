#pragma once
// Small self-contained SVG charts for the HTML report: scatter and line series on linear or log axes
// with ticks, no scripts and no external resources, so a report opens anywhere, offline.
#include <string>
#include <vector>

namespace demcal::calibration {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;  // same length; non-finite pairs are left out
  std::string color = "#1f77b4";
  bool line = false;          // polyline through the points instead of dots
};

struct PlotSpec {
  std::string title, x_label, y_label;
  bool log_y = false;  // needs positive y; non-positive values are left out
  int width = 420, height = 280;
  bool legend = true;  // a legend in the frame when there are several series
};

// The series' labels and colours as an HTML legend, for a grid of plots that share them.
std::string html_legend(const std::vector<PlotSeries>& series);

// An <svg> element with class "plot" and data-points = the number of points drawn. A plot with no
// drawable point says so inside the frame.
std::string svg_plot(const PlotSpec& spec, const std::vector<PlotSeries>& series);

// HTML-escapes text for element content and attribute values.
std::string html_escape(const std::string& text);

// A compact number: 4 significant digits, no trailing zeros.
std::string short_number(double value);

}  // namespace demcal::calibration
