#include "calibration/report/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace demcal::calibration {

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string short_number(double value) {
  if (!std::isfinite(value)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", value);
  return buf;
}

namespace {

// "Nice" tick values covering [lo, hi]: steps of 1, 2 or 5 times a power of ten, about five of them.
std::vector<double> nice_ticks(double lo, double hi) {
  const double span = hi - lo;
  const double raw = span / 5.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double unit = raw / power;
  const double step = (unit < 1.5 ? 1.0 : unit < 3.5 ? 2.0 : unit < 7.5 ? 5.0 : 10.0) * power;
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * span; t += step) ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  return ticks;
}

// Log axis (values are log10): decades, or 1-2-5 within a decade when the span is under two
// decades, or every integer multiple when even that gives fewer than three ticks (under a decade).
std::vector<double> log_ticks(double lo, double hi) {
  std::vector<double> ticks;
  for (double k = std::ceil(lo); k <= hi; k += 1.0) ticks.push_back(k);
  if (ticks.size() >= 3) return ticks;
  for (const std::vector<double>& mantissas : {std::vector<double>{1, 2, 5}, std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9}}) {
    ticks.clear();
    for (double k = std::floor(lo); k <= hi; k += 1.0)
      for (double m : mantissas) {
        const double t = k + std::log10(m);
        if (t >= lo && t <= hi) ticks.push_back(t);
      }
    if (ticks.size() >= 3) break;
  }
  return ticks;
}

}  // namespace

std::string palette_color(int k) {
  static const char* const palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                        "#9467bd", "#8c564b", "#e377c2", "#17becf"};
  return palette[((k % 8) + 8) % 8];
}

std::string html_legend(const std::vector<PlotSeries>& series) {
  std::ostringstream o;
  o << "<p class=\"legend\">";
  for (const PlotSeries& s : series)
    o << "<span style=\"display:inline-block;width:10px;height:10px;background:" << s.color
      << ";margin:0 4px 0 12px\"></span>" << html_escape(s.label);
  o << "</p>";
  return o.str();
}

std::string svg_plot(const PlotSpec& spec, const std::vector<PlotSeries>& series) {
  const double left = 62, right = 12, top = 28, bottom = 42;
  const double w = spec.width - left - right, h = spec.height - top - bottom;
  // Axes work in transformed units (log10 on a log axis); only ticks and tooltips show raw values.
  const auto x_of = [&](double x) { return spec.log_x ? std::log10(x) : x; };
  const auto y_of = [&](double y) { return spec.log_y ? std::log10(y) : y; };
  const auto x_ok = [&](double x) { return std::isfinite(x) && (!spec.log_x || x > 0.0); };
  const auto y_ok = [&](double y) { return std::isfinite(y) && (!spec.log_y || y > 0.0); };
  const auto usable = [&](double x, double y) { return x_ok(x) && y_ok(y); };
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  int points = 0;
  for (const PlotSeries& s : series)
    for (size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      if (!usable(s.x[k], s.y[k])) continue;
      x_lo = std::min(x_lo, x_of(s.x[k]));
      x_hi = std::max(x_hi, x_of(s.x[k]));
      y_lo = std::min(y_lo, y_of(s.y[k]));
      y_hi = std::max(y_hi, y_of(s.y[k]));
      ++points;
    }
  std::ostringstream o;
  o << "<svg class=\"plot\" data-points=\"" << points << "\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << spec.width
    << "\" height=\"" << spec.height << "\" viewBox=\"0 0 " << spec.width << ' ' << spec.height << "\">";
  o << "<text x=\"" << spec.width / 2 << "\" y=\"16\" text-anchor=\"middle\" font-size=\"13\" font-weight=\"bold\">"
    << html_escape(spec.title) << "</text>";
  o << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << w << "\" height=\"" << h
    << "\" fill=\"none\" stroke=\"#999\"/>";
  if (points == 0) {
    o << "<text x=\"" << left + w / 2 << "\" y=\"" << top + h / 2 << "\" text-anchor=\"middle\" font-size=\"12\" fill=\"#666\">"
      << "no data</text></svg>";
    return o.str();
  }
  // Reference lines widen the ranges only once there are points: a threshold alone is no plot.
  for (const ReferenceLine& l : spec.lines) {
    if (l.horizontal && y_ok(l.value)) {
      y_lo = std::min(y_lo, y_of(l.value));
      y_hi = std::max(y_hi, y_of(l.value));
    } else if (!l.horizontal && x_ok(l.value)) {
      x_lo = std::min(x_lo, x_of(l.value));
      x_hi = std::max(x_hi, x_of(l.value));
    }
  }
  // Pad degenerate and tight ranges so every point sits inside the frame; a log axis by at least
  // a tenth of a decade, so that one value still gets ticks around it.
  const auto widen = [](double& lo, double& hi, bool log) {
    double pad = hi > lo ? 0.05 * (hi - lo) : std::max(std::abs(lo) * 0.1, 1e-12);
    if (log) pad = std::max(pad, 0.1);
    lo -= pad;
    hi += pad;
  };
  widen(x_lo, x_hi, spec.log_x);
  widen(y_lo, y_hi, spec.log_y);
  const auto px_t = [&](double t) { return left + (t - x_lo) / (x_hi - x_lo) * w; };
  const auto py_t = [&](double t) { return top + h - (t - y_lo) / (y_hi - y_lo) * h; };
  const auto px = [&](double x) { return px_t(x_of(x)); };
  const auto py = [&](double y) { return py_t(y_of(y)); };
  // Bands and lines first, under the data.
  for (const ReferenceLine& l : spec.lines) {
    if (l.horizontal ? !y_ok(l.value) : !x_ok(l.value)) continue;
    const std::string tooltip = html_escape(l.tooltip.empty() ? l.label : l.tooltip);
    const double at = l.horizontal ? py(l.value) : px(l.value);
    if (l.shade) {
      if (l.horizontal)
        o << "<rect x=\"" << left << "\" y=\"" << at << "\" width=\"" << w << "\" height=\"" << top + h - at;
      else
        o << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << at - left << "\" height=\"" << h;
      o << "\" fill=\"" << l.color << "\" fill-opacity=\"0.15\"><title>" << tooltip << "</title></rect>";
    } else {
      o << "<line class=\"reference\" x1=\"" << (l.horizontal ? left : at) << "\" y1=\"" << (l.horizontal ? at : top)
        << "\" x2=\"" << (l.horizontal ? left + w : at) << "\" y2=\"" << (l.horizontal ? at : top + h) << "\" stroke=\""
        << l.color << "\" stroke-width=\"1.2\"" << (l.dashed ? " stroke-dasharray=\"5,3\"" : "") << "><title>"
        << tooltip << "</title></line>";
    }
    if (l.label.empty()) continue;
    if (l.horizontal)
      o << "<text x=\"" << (l.label_at_end ? left + w - 4 : left + 4) << "\" y=\"" << (l.label_below ? at + 11 : at - 3)
        << "\" font-size=\"10\" fill=\"" << l.color << "\"" << (l.label_at_end ? " text-anchor=\"end\"" : "") << ">"
        << html_escape(l.label) << "</text>";
    else
      o << "<text transform=\"translate(" << at - 3 << ',' << top + 4 << ") rotate(-90)\" text-anchor=\"end\" "
        << "font-size=\"10\" fill=\"" << l.color << "\">" << html_escape(l.label) << "</text>";
  }
  o << "<g font-size=\"10\" fill=\"#333\">";
  for (double t : spec.log_x ? log_ticks(x_lo, x_hi) : nice_ticks(x_lo, x_hi))
    o << "<line x1=\"" << px_t(t) << "\" y1=\"" << top + h << "\" x2=\"" << px_t(t) << "\" y2=\"" << top + h + 4
      << "\" stroke=\"#999\"/><text x=\"" << px_t(t) << "\" y=\"" << top + h + 15 << "\" text-anchor=\"middle\">"
      << short_number(spec.log_x ? std::pow(10.0, t) : t) << "</text>";
  for (double t : spec.log_y ? log_ticks(y_lo, y_hi) : nice_ticks(y_lo, y_hi))
    o << "<line x1=\"" << left - 4 << "\" y1=\"" << py_t(t) << "\" x2=\"" << left << "\" y2=\"" << py_t(t)
      << "\" stroke=\"#999\"/><text x=\"" << left - 6 << "\" y=\"" << py_t(t) + 3 << "\" text-anchor=\"end\">"
      << short_number(spec.log_y ? std::pow(10.0, t) : t) << "</text>";
  o << "</g>";
  o << "<text x=\"" << left + w / 2 << "\" y=\"" << spec.height - 8 << "\" text-anchor=\"middle\" font-size=\"11\">"
    << html_escape(spec.x_label + (spec.log_x ? " (log)" : "")) << "</text>";
  o << "<text transform=\"translate(13," << top + h / 2 << ") rotate(-90)\" text-anchor=\"middle\" font-size=\"11\">"
    << html_escape(spec.y_label + (spec.log_y ? " (log)" : "")) << "</text>";
  for (const PlotSeries& s : series) {
    if (s.line) {
      o << "<polyline fill=\"none\" stroke=\"" << s.color << "\" stroke-width=\"1.2\" points=\"";
      for (size_t k = 0; k < s.x.size() && k < s.y.size(); ++k)
        if (usable(s.x[k], s.y[k])) o << px(s.x[k]) << ',' << py(s.y[k]) << ' ';
      o << "\"><title>" << html_escape(s.label) << "</title></polyline>";
      continue;
    }
    for (size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      if (!usable(s.x[k], s.y[k])) continue;
      o << "<circle cx=\"" << px(s.x[k]) << "\" cy=\"" << py(s.y[k]) << "\" ";
      if (s.ring)
        o << "r=\"7\" fill=\"none\" stroke=\"" << s.color << "\" stroke-width=\"1.5\">";
      else
        o << "r=\"3\" fill=\"" << s.color << "\" fill-opacity=\"0.75\">";
      o << "<title>" << html_escape(s.label) << ": " << short_number(s.x[k]) << ", " << short_number(s.y[k])
        << "</title></circle>";
      // A label left of the dot when it sits in the right half, so it stays inside the frame.
      if (k < s.point_labels.size() && !s.point_labels[k].empty()) {
        const bool right_half = px(s.x[k]) > left + w / 2;
        o << "<text x=\"" << px(s.x[k]) + (right_half ? -8 : 8) << "\" y=\"" << py(s.y[k]) - 5 << "\" font-size=\"10\""
          << (right_half ? " text-anchor=\"end\"" : "") << ">" << html_escape(s.point_labels[k]) << "</text>";
      }
    }
  }
  // Legend when several series.
  if (spec.legend && series.size() > 1) {
    double y = top + 12;
    for (const PlotSeries& s : series) {
      o << "<rect x=\"" << left + w - 120 << "\" y=\"" << y - 8 << "\" width=\"8\" height=\"8\" fill=\"" << s.color
        << "\"/><text x=\"" << left + w - 108 << "\" y=\"" << y << "\" font-size=\"10\">" << html_escape(s.label) << "</text>";
      y += 12;
    }
  }
  o << "</svg>";
  return o.str();
}

}  // namespace demcal::calibration
