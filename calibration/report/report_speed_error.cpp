#include "calibration/report/report_speed_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "calibration/report/svg_plot.hpp"

namespace demcal::calibration {

namespace {

std::string percent(const std::optional<double>& v) {
  if (!v) return "–";
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(2);
  o << *v * 100 << " %";
  return o.str();
}

// Two significant digits: a wall-time ratio is not known better than that.
std::string speedup_text(double ratio) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g", ratio);
  return buf;
}

std::string threshold_text(double max_error) { return short_number(max_error * 100) + " %"; }

// Some level beside the reference has an error: there is something to plot.
bool comparable(const MeasurementSpeedError& m) {
  return std::any_of(m.levels.begin(), m.levels.end(), [](const LevelRow& r) { return r.level != 0 && r.error; });
}

// Every other level gives exactly the reference's value (a count, a fixed geometry): a log-log
// plot of nothing but zeros says less than one line does.
bool identical_everywhere(const MeasurementSpeedError& m) {
  return std::all_of(m.levels.begin(), m.levels.end(), [](const LevelRow& r) { return !r.error || *r.error == 0.0; });
}

const LevelRow* row_of(const MeasurementSpeedError& m, int level) {
  const auto it = std::find_if(m.levels.begin(), m.levels.end(), [&](const LevelRow& r) { return r.level == level; });
  return it == m.levels.end() ? nullptr : &*it;
}

std::optional<double> reference_noise(const MeasurementSpeedError& m) {
  std::optional<double> noise;
  for (const LevelRow& r : m.levels)
    if (r.reference_noise) noise = std::max(noise.value_or(0.0), *r.reference_noise);
  return noise;
}

// A log axis cannot show an error of 0 (level 0's own, or a level that matches it exactly): those
// are drawn on a floor line a factor 4 below the smallest positive value the plot shows.
double zero_floor(const SpeedErrorAnalysis& a, const MeasurementSpeedError& m) {
  double smallest = a.max_error > 0 ? a.max_error : std::numeric_limits<double>::infinity();
  for (const LevelRow& r : m.levels) {
    if (r.error && *r.error > 0) smallest = std::min(smallest, *r.error);
    if (r.reference_noise && *r.reference_noise > 0) smallest = std::min(smallest, *r.reference_noise);
  }
  return std::isfinite(smallest) ? smallest / 4 : 1e-3;
}

std::string cheapest_text(const SpeedErrorAnalysis& a, const MeasurementSpeedError& m) {
  std::ostringstream o;
  o << "Cheapest within " << threshold_text(a.max_error) << ": ";
  const LevelRow* best = m.cheapest_within ? row_of(m, *m.cheapest_within) : nullptr;
  const LevelRow* reference = row_of(m, 0);
  if (!best) return o.str() + "none (level 0 has no comparable value).";
  if (best->level == 0) return o.str() + "only the reference, level 0 (" + html_escape(best->name) + ").";
  o << "<b>" << html_escape(best->name) << "</b> (level " << best->level << "), " << short_number(best->wall_seconds)
    << " s a trial";
  if (reference && best->wall_seconds > 0)
    o << ", " << speedup_text(reference->wall_seconds / best->wall_seconds) << "&times; cheaper than the reference";
  o << "; error " << percent(best->error);
  const std::optional<double> noise = reference_noise(m);
  if (best->error && noise && *best->error < 2 * *noise)
    o << ", within twice the reference's noise (" << percent(noise) << ")";
  o << '.';
  return o.str();
}

std::string plot_of(const SpeedErrorAnalysis& a, const MeasurementSpeedError& m) {
  const double floor = zero_floor(a, m);
  const auto shown = [&](const LevelRow& r) { return *r.error > 0 ? *r.error : floor; };
  std::vector<PlotSeries> series;
  PlotSeries front{"Pareto front", {}, {}, "#444", true};
  for (const LevelRow& r : m.levels) {
    if (!r.error) continue;
    const std::string label = r.level == 0 ? r.name + " (level 0)" : *r.error == 0 ? r.name + " (error 0)" : r.name;
    series.push_back({r.name, {r.wall_seconds}, {shown(r)}, palette_color(r.level)});
    series.back().point_labels = {label};
    if (r.pareto) {
      front.x.push_back(r.wall_seconds);
      front.y.push_back(shown(r));
    }
  }
  // m.levels is by level, the front is drawn by cost.
  std::vector<std::size_t> order(front.x.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return front.x[i] < front.x[j]; });
  PlotSeries sorted_front = front;
  for (std::size_t k = 0; k < order.size(); ++k) {
    sorted_front.x[k] = front.x[order[k]];
    sorted_front.y[k] = front.y[order[k]];
  }
  series.insert(series.begin(), sorted_front);
  if (const LevelRow* best = m.cheapest_within ? row_of(m, *m.cheapest_within) : nullptr; best && best->error) {
    PlotSeries ring{"cheapest within " + threshold_text(a.max_error), {best->wall_seconds}, {shown(*best)}, "#000"};
    ring.ring = true;
    series.push_back(ring);
  }
  PlotSpec spec{m.measurement, "wall seconds per trial", "error vs level 0", true, 400, 290, false};
  spec.log_x = true;
  // Labels: the threshold's at the right end (the cheap levels sit left), the noise's at the left
  // end under its line, so that the two stay apart when they are close; the band and the floor
  // are explained above the plots, their tooltips name them.
  spec.lines.push_back({true, a.max_error, "max error " + threshold_text(a.max_error), "#d62728", true, false, true});
  if (const std::optional<double> noise = reference_noise(m); noise && *noise > 0) {
    spec.lines.push_back({true, 2 * *noise, "", "#2ca02c", false, true, false, false, "below twice the reference's noise"});
    spec.lines.push_back({true, *noise, "noise " + percent(noise), "#2ca02c", true, false, false, true});
  }
  spec.lines.push_back({true, floor, "", "#999", true, false, false, false, "error 0 (a log axis has no 0)"});
  return svg_plot(spec, series);
}

std::string table_of(const SpeedErrorAnalysis& a, const std::vector<const MeasurementSpeedError*>& measurements) {
  std::ostringstream o;
  o << "<table id=\"speed-error\"><tr><th>measurement</th><th>level</th><th>name</th><th>trials</th><th>wall s</th>"
       "<th>cpu s</th><th>particle-steps</th><th>mean</th><th>error</th><th>reference noise</th><th>front</th></tr>";
  for (const MeasurementSpeedError* m : measurements) {
    bool first = true;
    for (const LevelRow& r : m->levels) {
      const bool cheapest = m->cheapest_within && *m->cheapest_within == r.level;
      o << "<tr" << (cheapest ? " class=\"cheapest\" title=\"cheapest within the max error\"" : "") << ">";
      if (first) o << "<td rowspan=\"" << m->levels.size() << "\">" << html_escape(m->measurement) << "</td>";
      first = false;
      const char* verdict = r.level == 0 || !r.error ? "num" : *r.error <= a.max_error ? "num pass" : "num fail";
      o << "<td class=\"num\">" << r.level << "</td><td>" << html_escape(r.name) << "</td><td class=\"num\">" << r.trials
        << "</td><td class=\"num\">" << short_number(r.wall_seconds) << "</td><td class=\"num\">"
        << (r.cpu_seconds ? short_number(*r.cpu_seconds) : "–") << "</td><td class=\"num\">"
        << short_number(r.particle_steps) << "</td><td class=\"num\">" << (r.mean ? short_number(*r.mean) : "–")
        << "</td><td class=\"" << verdict << "\">" << percent(r.error) << "</td><td class=\"num\">"
        << percent(r.reference_noise) << "</td><td>" << (r.pareto ? "*" : "") << "</td></tr>";
    }
  }
  o << "</table>";
  return o.str();
}

std::string names_of(const std::vector<const MeasurementSpeedError*>& ms) {
  std::string out;
  for (const MeasurementSpeedError* m : ms) out += (out.empty() ? "" : ", ") + html_escape(m->measurement);
  return out;
}

}  // namespace

std::string speed_error_html(const SpeedErrorAnalysis& a, const std::set<std::string>& scored, int max_plots) {
  std::ostringstream o;
  o << "<h2 id=\"speed-against-error\">Speed against error (fidelity levels)</h2>";
  std::set<int> levels;
  for (const MeasurementSpeedError& m : a.measurements)
    for (const LevelRow& r : m.levels) levels.insert(r.level);
  if (a.level_names.size() < 2 && levels.size() < 2) {
    o << "<p class=\"note\" id=\"single-level\">One fidelity level in this store: no other level to compare its cost "
         "and error with.</p>";
    return o.str();
  }
  if (!a.note.empty()) o << "<p class=\"note\">" << html_escape(a.note) << ".</p>";
  std::vector<const MeasurementSpeedError*> plotted, identical, incomparable;
  for (const MeasurementSpeedError& m : a.measurements)
    (!comparable(m) ? incomparable : identical_everywhere(m) ? identical : plotted).push_back(&m);
  // A study that scores some measurements is calibrated on those: the others (particle counts,
  // time steps, every wall's forces) would bury them, so they are named, not drawn.
  std::vector<const MeasurementSpeedError*> unscored;
  if (std::any_of(plotted.begin(), plotted.end(), [&](const auto* m) { return scored.count(m->measurement) > 0; })) {
    const auto split = std::stable_partition(plotted.begin(), plotted.end(),
                                             [&](const auto* m) { return scored.count(m->measurement) > 0; });
    unscored.assign(split, plotted.end());
    plotted.erase(split, plotted.end());
  }
  if (plotted.empty()) {
    if (a.note.empty()) o << "<p class=\"note\">No measurement differs between the levels.</p>";
  } else {
    o << "<p class=\"note\">The numbers of <code>demcal analyze DB --speed-error</code>. Per measurement, each level's "
         "wall seconds per trial against its error = |mean &minus; mean(level 0)| / |mean(level 0)|, the largest over "
         "the design points that ran at both. Grey line: the Pareto front (no level is both cheaper and closer). "
         "Dashed red: the max error, "
      << threshold_text(a.max_error)
      << ". Green: the reference's noise (its standard error / |mean|); an error in the shaded band, below twice it, "
         "cannot be told from replicate scatter. Ringed: the cheapest level within the max error. Level 0 and errors "
         "of exactly 0 sit on the dotted &ldquo;error 0&rdquo; line, since a log axis has no 0.</p>";
    std::vector<PlotSeries> legend;
    for (int level : levels) {
      const LevelRow* r = row_of(*plotted.front(), level);
      legend.push_back({"level " + std::to_string(level) + (r ? " " + r->name : ""), {}, {}, palette_color(level)});
    }
    o << html_legend(legend) << "<div class=\"plots\">";
    const std::size_t shown = std::min(plotted.size(), std::size_t(std::max(0, max_plots)));
    for (std::size_t k = 0; k < shown; ++k)
      o << "<figure class=\"speed-error\">" << plot_of(a, *plotted[k]) << "<figcaption class=\"note\">"
        << cheapest_text(a, *plotted[k]) << "</figcaption></figure>";
    o << "</div>";
    if (plotted.size() > shown)
      o << "<p class=\"note\">" << plotted.size() - shown << " further measurements are in the table only.</p>";
    o << table_of(a, plotted);
  }
  if (!unscored.empty())
    o << "<p class=\"note\">" << unscored.size() << " measurements the study does not score also differ between "
      << "the levels (<code>demcal analyze DB --speed-error</code> prints them): " << names_of(unscored) << ".</p>";
  if (!identical.empty())
    o << "<p class=\"note\">The same at every level (error 0): " << names_of(identical) << ".</p>";
  if (!incomparable.empty())
    o << "<p class=\"note\">No level to compare with level 0 (its mean is 0, or no other level has values): "
      << names_of(incomparable) << ".</p>";
  return o.str();
}

}  // namespace demcal::calibration
