#include "calibration/svg_plot.hpp"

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

// Log axis (values are log10): decades, or 1-2-5 within a decade when the span is under two decades.
std::vector<double> log_ticks(double lo, double hi) {
  std::vector<double> ticks;
  for (double k = std::ceil(lo); k <= hi; k += 1.0) ticks.push_back(k);
  if (ticks.size() >= 3) return ticks;
  ticks.clear();
  for (double k = std::floor(lo); k <= hi; k += 1.0)
    for (double m : {1.0, 2.0, 5.0}) {
      const double t = k + std::log10(m);
      if (t >= lo && t <= hi) ticks.push_back(t);
    }
  return ticks;
}

}  // namespace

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
  const auto y_of = [&](double y) { return spec.log_y ? std::log10(y) : y; };
  const auto usable = [&](double x, double y) { return std::isfinite(x) && std::isfinite(y) && (!spec.log_y || y > 0.0); };
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  int points = 0;
  for (const PlotSeries& s : series)
    for (size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      if (!usable(s.x[k], s.y[k])) continue;
      x_lo = std::min(x_lo, s.x[k]);
      x_hi = std::max(x_hi, s.x[k]);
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
  // Pad degenerate and tight ranges so every point sits inside the frame.
  const auto widen = [](double& lo, double& hi) {
    const double pad = hi > lo ? 0.05 * (hi - lo) : std::max(std::abs(lo) * 0.1, 1e-12);
    lo -= pad;
    hi += pad;
  };
  widen(x_lo, x_hi);
  widen(y_lo, y_hi);
  const auto px = [&](double x) { return left + (x - x_lo) / (x_hi - x_lo) * w; };
  const auto py = [&](double y) { return top + h - (y_of(y) - y_lo) / (y_hi - y_lo) * h; };
  o << "<g font-size=\"10\" fill=\"#333\">";
  for (double t : nice_ticks(x_lo, x_hi))
    o << "<line x1=\"" << px(t) << "\" y1=\"" << top + h << "\" x2=\"" << px(t) << "\" y2=\"" << top + h + 4
      << "\" stroke=\"#999\"/><text x=\"" << px(t) << "\" y=\"" << top + h + 15 << "\" text-anchor=\"middle\">"
      << short_number(t) << "</text>";
  for (double t : spec.log_y ? log_ticks(y_lo, y_hi) : nice_ticks(y_lo, y_hi)) {
    const double y = top + h - (t - y_lo) / (y_hi - y_lo) * h;
    o << "<line x1=\"" << left - 4 << "\" y1=\"" << y << "\" x2=\"" << left << "\" y2=\"" << y
      << "\" stroke=\"#999\"/><text x=\"" << left - 6 << "\" y=\"" << y + 3 << "\" text-anchor=\"end\">"
      << (spec.log_y ? short_number(std::pow(10.0, t)) : short_number(t)) << "</text>";
  }
  o << "</g>";
  o << "<text x=\"" << left + w / 2 << "\" y=\"" << spec.height - 8 << "\" text-anchor=\"middle\" font-size=\"11\">"
    << html_escape(spec.x_label) << "</text>";
  o << "<text transform=\"translate(13," << top + h / 2 << ") rotate(-90)\" text-anchor=\"middle\" font-size=\"11\">"
    << html_escape(spec.y_label + (spec.log_y ? " (log)" : "")) << "</text>";
  for (const PlotSeries& s : series) {
    if (s.line) {
      o << "<polyline fill=\"none\" stroke=\"" << s.color << "\" stroke-width=\"1.2\" points=\"";
      for (size_t k = 0; k < s.x.size() && k < s.y.size(); ++k)
        if (usable(s.x[k], s.y[k])) o << px(s.x[k]) << ',' << py(s.y[k]) << ' ';
      o << "\"><title>" << html_escape(s.label) << "</title></polyline>";
    } else {
      for (size_t k = 0; k < s.x.size() && k < s.y.size(); ++k)
        if (usable(s.x[k], s.y[k]))
          o << "<circle cx=\"" << px(s.x[k]) << "\" cy=\"" << py(s.y[k]) << "\" r=\"3\" fill=\"" << s.color
            << "\" fill-opacity=\"0.75\"><title>" << html_escape(s.label) << ": " << short_number(s.x[k]) << ", "
            << short_number(s.y[k]) << "</title></circle>";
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
