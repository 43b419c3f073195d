#pragma once
// Small self-contained SVG charts for the HTML report: scatter and line series on linear or log axes
// with ticks, reference lines and shaded bands, no scripts and no external resources, so a report
// opens anywhere, offline.
#include <string>
#include <vector>

namespace demcal::calibration {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;  // same length; non-finite pairs are left out
  std::string color = "#1f77b4";
  bool line = false;          // polyline through the points instead of dots
  bool ring = false;          // open circles around the points (to mark some of another series)
  std::vector<std::string> point_labels = {};  // optional, one per point: written beside its dot
};

// A horizontal (y = value) or vertical (x = value) line across the frame, with its label (if any)
// at one end; `shade` fills the frame below a horizontal line (left of a vertical one) instead.
struct ReferenceLine {
  bool horizontal = true;
  double value = 0;
  std::string label;
  std::string color = "#666";
  bool dashed = true;
  bool shade = false;
  bool label_at_end = false;  // right end of a horizontal line (top of a vertical one)
  bool label_below = false;   // under a horizontal line, not above it
  std::string tooltip = {};   // the hover text; empty: the label
};

struct PlotSpec {
  std::string title, x_label, y_label;
  bool log_y = false;  // needs positive y; non-positive values are left out
  int width = 420, height = 280;
  bool legend = true;  // a legend in the frame when there are several series
  bool log_x = false;  // needs positive x, like log_y
  std::vector<ReferenceLine> lines = {};  // the axis ranges include them, so they are always in view
};

// The k-th colour of the report's palette (it repeats after eight), so that a fidelity level or a
// model combination has the same colour in every plot.
std::string palette_color(int k);

// The series' labels and colours as an HTML legend, for a grid of plots that share them.
std::string html_legend(const std::vector<PlotSeries>& series);

// An <svg> element with class "plot" and data-points = the number of series points drawn
// (reference lines are not counted). A plot with no drawable point says so inside the frame.
std::string svg_plot(const PlotSpec& spec, const std::vector<PlotSeries>& series);

// HTML-escapes text for element content and attribute values.
std::string html_escape(const std::string& text);

// A compact number: 4 significant digits, no trailing zeros.
std::string short_number(double value);

}  // namespace demcal::calibration
