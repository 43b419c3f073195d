#include "calibration/report/report_html.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "calibration/analysis/speed_error.hpp"
#include "calibration/report/report_conditions.hpp"
#include "calibration/report/report_least_squares.hpp"
#include "calibration/report/report_parameters.hpp"
#include "calibration/report/report_speed_error.hpp"
#include "calibration/report/svg_plot.hpp"
#include "calibration/report/trace_abscissa.hpp"

namespace demcal::calibration {

namespace {

std::string combination_of(const std::string& n, const std::string& t, const std::string& a, const std::string& r) {
  return n + " + " + t + " + " + a + " + " + r;
}

std::string combination_of(const db::RankingRow& row) {
  return combination_of(row.normal, row.tangential, row.adhesion, row.rolling);
}

// Measurement names the study scores (targets and the criterion's forces): their responses come first.
// The measurements any study of the store scores (a store of stages holds one study per stage, each
// with its own targets and criterion).
std::set<std::string> scored_measurements(const db::Store& store) {
  std::set<std::string> out;
  db::Statement q = store.connection().prepare("SELECT json FROM study ORDER BY id");
  while (q.step()) {
    const nlohmann::json study = nlohmann::json::parse(q.column_text(0), nullptr, false);
    if (!study.is_object()) continue;
    if (study.contains("targets") && study["targets"].is_array())
      for (const auto& t : study["targets"])
        if (t.is_object() && t.contains("measurement") && t["measurement"].is_string())
          out.insert(t["measurement"].get<std::string>());
    if (study.contains("criterion") && study["criterion"].is_object() && study["criterion"].contains("forces"))
      for (const auto& f : study["criterion"]["forces"])
        if (f.is_string()) out.insert(f.get<std::string>());
  }
  return out;
}

// The study's name; for a study of stages, the name of the whole chain rather than its first stage's.
std::string study_name(const db::Store& store) {
  db::Statement has = store.connection().prepare("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'stages'");
  if (has.step()) {
    db::Statement staged = store.connection().prepare("SELECT staged_name FROM stages ORDER BY position LIMIT 1");
    if (staged.step()) return staged.column_text(0);
  }
  db::Statement q = store.connection().prepare("SELECT name FROM study ORDER BY id LIMIT 1");
  return q.step() ? q.column_text(0) : std::string("(no study)");
}

const char* const kStyle =
    "body{font-family:sans-serif;margin:24px;color:#222}h1{font-size:20px}h2{font-size:16px;margin-top:28px}"
    "table{border-collapse:collapse;font-size:12px}td,th{border:1px solid #ccc;padding:3px 6px;text-align:left}"
    "th{background:#f2f2f2}td.pass{background:#d7f0d2}td.fail{background:#f6d3d3}td.num{text-align:right}"
    ".plots{display:flex;flex-wrap:wrap;gap:8px}.note{color:#555;font-size:12px}h3.level{font-size:14px}"
    "figure.speed-error{margin:0;width:400px}tr.cheapest td{font-weight:bold}";

void counts_section(std::ostringstream& o, const db::Store& store) {
  const db::TrialCounts c = store.trial_counts();
  o << "<p>Trials: " << c.total() << " (complete " << c.complete << ", failed " << c.failed << ", unstable "
    << c.unstable << ", running " << c.running << ", pending " << c.pending << ").</p>";
}

// A point's parameters as "name value" pairs at 4 significant digits (the store keeps them exactly).
std::string parameters_text(const nlohmann::json& parameters) {
  std::string out;
  for (const auto& [name, v] : parameters.items()) {
    if (!out.empty()) out += ", ";
    out += name + " " + (v.is_number() ? short_number(v.get<double>()) : v.dump());
  }
  return out;
}

void ranking_section(std::ostringstream& o, const std::vector<db::RankingRow>& rows, int top) {
  o << "<h2>Ranking</h2><table id=\"ranking\"><tr><th>rank</th><th>point</th><th>normal</th><th>tangential</th>"
       "<th>adhesion</th><th>rolling</th><th>parameters</th><th>criteria</th><th>objective</th><th>replicates</th>"
       "<th>wall s</th><th>fidelity</th></tr>";
  for (int k = 0; k < int(rows.size()) && k < top; ++k) {
    const db::RankingRow& r = rows[k];
    o << "<tr><td>" << r.rank << "</td><td>" << r.point_id << "</td><td>" << html_escape(r.normal) << "</td><td>"
      << html_escape(r.tangential) << "</td><td>" << html_escape(r.adhesion) << "</td><td>" << html_escape(r.rolling)
      << "</td><td>" << html_escape(parameters_text(r.parameters)) << "</td><td class=\""
      // A study without criteria has nothing to fail: no colour rather than red.
      << (r.criteria_total == 0 ? "" : r.criteria_passed == r.criteria_total ? "pass" : "fail") << "\">" << r.criteria_passed
      << "/" << r.criteria_total << "</td><td class=\"num\">" << (r.objective ? short_number(*r.objective) : "–")
      << "</td><td class=\"num\">" << r.replicates << "</td><td class=\"num\">" << short_number(r.wall_seconds)
      << "</td><td class=\"num\">" << r.fidelity_level << "</td></tr>";
  }
  o << "</table>";
  if (int(rows.size()) > top) o << "<p class=\"note\">" << rows.size() - top << " more points: demcal rank DB.</p>";
}

// Each combination at its best-ranked point, against every criterion any of them was scored on.
void matrix_section(std::ostringstream& o, const db::Store& store, const std::vector<db::RankingRow>& rows) {
  std::vector<const db::RankingRow*> best;
  std::set<std::string> seen;
  for (const db::RankingRow& r : rows)
    if (seen.insert(combination_of(r)).second) best.push_back(&r);
  std::vector<std::vector<db::CriterionScore>> scores;
  std::vector<std::string> names;
  for (const db::RankingRow* r : best) {
    scores.push_back(store.show_point(r->point_id).scores);
    for (const db::CriterionScore& s : scores.back())
      if (std::find(names.begin(), names.end(), s.name) == names.end()) names.push_back(s.name);
  }
  o << "<h2>Pass/fail: combinations &times; criteria</h2>";
  if (names.empty()) {
    o << "<p class=\"note\">No criteria or targets were scored.</p>";
    return;
  }
  o << "<p class=\"note\">Each combination at its best point; a cell shows the point's mean value and passes when it "
       "lies within the criterion's range.</p><table id=\"matrix\"><tr><th>combination</th><th>point</th><th>level</th>";
  for (const std::string& n : names) o << "<th>" << html_escape(n) << "</th>";
  o << "</tr>";
  for (size_t k = 0; k < best.size(); ++k) {
    o << "<tr><td>" << html_escape(combination_of(*best[k])) << "</td><td>" << best[k]->point_id
      << "</td><td class=\"num\">" << best[k]->fidelity_level << "</td>";
    for (const std::string& n : names) {
      const auto it = std::find_if(scores[k].begin(), scores[k].end(), [&](const auto& s) { return s.name == n; });
      if (it == scores[k].end()) {
        o << "<td></td>";
        continue;
      }
      o << "<td class=\"" << (it->passed ? "pass" : "fail") << "\" title=\"range "
        << (it->low ? short_number(*it->low) : "-inf") << " .. " << (it->high ? short_number(*it->high) : "inf") << "\">"
        << (it->value ? short_number(*it->value) : "–") << "</td>";
    }
    o << "</tr>";
  }
  o << "</table>";
}

void cost_section(std::ostringstream& o, const std::vector<db::RankingRow>& rows) {
  std::map<int, PlotSeries> by_level;
  bool positive = true;
  for (const db::RankingRow& r : rows) {
    if (!r.objective) continue;
    PlotSeries& s = by_level[r.fidelity_level];
    s.label = "fidelity " + std::to_string(r.fidelity_level);
    s.color = palette_color(r.fidelity_level);
    s.x.push_back(r.wall_seconds);
    s.y.push_back(*r.objective);
    positive = positive && *r.objective > 0.0;
  }
  std::vector<PlotSeries> series;
  for (auto& [level, s] : by_level) series.push_back(std::move(s));
  if (series.empty()) {  // a study without targets has no objective: one line, not an empty frame
    o << "<h2>Cost against objective</h2><p class=\"note\">No point has an objective (the study has no targets, "
         "or no point has a complete trial).</p>";
    return;
  }
  o << "<h2>Cost against objective</h2><p class=\"note\">Each point's wall time (all its trials) against its "
       "objective (lower is better), coloured by fidelity level.</p>"
    << svg_plot({"cost against objective", "wall time per point [s]", "objective", positive, 520, 320}, series);
}

std::vector<std::string> varied_parameters(const std::vector<const db::PointMeasurements*>& points) {
  std::map<std::string, std::set<double>> values;
  for (const auto* p : points)
    for (const auto& [name, v] : p->parameters.items())
      if (v.is_number()) values[name].insert(v.get<double>());
  std::vector<std::string> out;
  for (const auto& [name, set] : values)
    if (set.size() > 1) out.push_back(name);
  return out;
}

// One grid of plots, each measurement over each varied parameter, of the points of one level.
void response_plots(std::ostringstream& o, const std::vector<const db::PointMeasurements*>& points,
                    const std::map<std::int64_t, std::string>& combination, const std::map<std::string, int>& colour,
                    const std::set<std::string>& criteria, int max_measurements, const std::string& title_suffix) {
  const std::vector<std::string> params = varied_parameters(points);
  std::map<std::string, std::set<double>> seen;
  for (const auto* p : points)
    for (const auto& [name, v] : p->means) seen[name].insert(v);
  std::vector<std::string> measured;
  for (const auto& [name, values] : seen)
    if (values.size() > 1) measured.push_back(name);
  std::stable_sort(measured.begin(), measured.end(),
                   [&](const std::string& a, const std::string& b) { return criteria.count(a) > criteria.count(b); });
  if (params.empty() || measured.empty()) {
    o << "<p class=\"note\">No parameter or no measurement varies over the complete trials.</p>";
    return;
  }
  if (int(measured.size()) > max_measurements) {
    o << "<p class=\"note\">" << measured.size() - max_measurements << " further varying measurements left out.</p>";
    measured.resize(max_measurements);
  }
  // A parameter whose values are all positive and span a factor of 20 or more (a log-scaled range, a
  // stiffness over decades) is drawn on a log axis, where such designs spread their points evenly.
  std::map<std::string, bool> log_axis;
  for (const std::string& p : params) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto* pt : points)
      if (pt->parameters.contains(p) && pt->parameters[p].is_number()) {
        lo = std::min(lo, pt->parameters[p].get<double>());
        hi = std::max(hi, pt->parameters[p].get<double>());
      }
    log_axis[p] = lo > 0.0 && hi >= 20.0 * lo;
  }
  std::string legend;
  std::ostringstream grid;
  for (const std::string& m : measured)
    for (const std::string& p : params) {
      std::map<std::string, PlotSeries> by_combination;
      for (const auto* pt : points) {
        const auto it = pt->means.find(m);
        if (it == pt->means.end() || !pt->parameters.contains(p) || !pt->parameters[p].is_number()) continue;
        const auto named = combination.find(pt->point_id);
        const std::string c = named != combination.end() ? named->second : std::string("?");
        PlotSeries& s = by_combination[c];
        s.label = c;
        s.color = palette_color(colour.count(c) ? colour.at(c) : 0);
        s.x.push_back(pt->parameters[p].get<double>());
        s.y.push_back(it->second);
      }
      std::vector<PlotSeries> series;
      for (auto& [k, s] : by_combination) series.push_back(std::move(s));
      if (legend.empty()) legend = html_legend(series);
      PlotSpec spec{m + " vs " + p + title_suffix, p, m, false, 340, 240, false};
      spec.log_x = log_axis[p];
      grid << svg_plot(spec, series);
    }
  o << legend << "<div class=\"plots\">" << grid.str() << "</div>";
}

// The responses of each fidelity level apart: pooled, a coarse level's offset from the reference
// would read as scatter or, where the levels ran different points (a screen), as an effect.
void response_section(std::ostringstream& o, const std::vector<db::PointMeasurements>& points,
                      const std::vector<db::RankingRow>& rows, const std::set<std::string>& criteria,
                      int max_measurements, const std::vector<std::string>& level_names) {
  std::map<std::int64_t, std::string> combination;
  std::map<std::string, int> colour;
  for (const db::RankingRow& r : rows) {
    combination[r.point_id] = combination_of(r);
    colour.emplace(combination_of(r), int(colour.size()));
  }
  std::map<int, std::vector<const db::PointMeasurements*>> by_level;
  for (const auto& p : points) by_level[p.fidelity_level].push_back(&p);
  o << "<h2>Responses</h2>";
  if (by_level.empty()) {
    o << "<p class=\"note\">No point has a complete trial yet.</p>";
    return;
  }
  // Levels without a varied parameter (a ladder of one design point) get one line together.
  std::vector<std::string> without;
  std::map<int, std::vector<const db::PointMeasurements*>> drawn;
  for (const auto& [level, members] : by_level)
    if (varied_parameters(members).empty())
      without.push_back(fidelity_level_label(level_names, level));
    else
      drawn[level] = members;
  if (drawn.empty()) {
    o << "<p class=\"note\">No parameter varies between the points" << (by_level.size() > 1 ? " at any fidelity level" : "")
      << ": nothing to draw a response over.</p>";
    return;
  }
  o << "<p class=\"note\">Mean over each point's complete trials; colours are model combinations.";
  if (by_level.size() > 1) o << " Each fidelity level is drawn on its own, never pooled with another.";
  o << "</p>";
  for (const auto& [level, members] : drawn) {
    std::string suffix;
    if (by_level.size() > 1) {
      const std::string label = fidelity_level_label(level_names, level);
      o << "<h3 class=\"level\">" << html_escape(label) << ": " << members.size() << " point(s)</h3>";
      suffix = " at level " + std::to_string(level);
    }
    response_plots(o, members, combination, colour, criteria, max_measurements, suffix);
  }
  if (!without.empty()) {
    o << "<p class=\"note\">No parameter varies between the points of ";
    for (std::size_t k = 0; k < without.size(); ++k) o << (k ? ", " : "") << html_escape(without[k]);
    o << ".</p>";
  }
}

void failures_section(std::ostringstream& o, const db::Store& store) {
  db::Statement q = store.connection().prepare(
      "SELECT status, COALESCE(reason, ''), COUNT(*) FROM trials WHERE status IN ('failed', 'unstable') "
      "GROUP BY status, reason ORDER BY COUNT(*) DESC LIMIT 20");
  std::ostringstream rows;
  int n = 0;
  while (q.step()) {
    rows << "<tr><td>" << html_escape(q.column_text(0)) << "</td><td class=\"num\">" << q.column_int64(2) << "</td><td>"
         << html_escape(q.column_text(1)) << "</td></tr>";
    ++n;
  }
  o << "<h2>Failed and unstable trials</h2>";
  if (n == 0) o << "<p class=\"note\">None.</p>";
  else o << "<table id=\"failures\"><tr><th>status</th><th>trials</th><th>reason</th></tr>" << rows.str() << "</table>";
}

// A stored series is a JSON object of equal-length numeric arrays; trace_abscissa says which is the abscissa.
void traces_section(std::ostringstream& o, const db::Store& store, const std::vector<db::RankingRow>& rows, int points) {
  o << "<h2>Force traces of the best points</h2>";
  int drawn = 0;
  std::ostringstream plots;
  for (int k = 0; k < int(rows.size()) && k < points; ++k) {
    const db::PointDetail d = store.show_point(rows[k].point_id);
    for (const db::TrialDetail& t : d.trials) {
      if (t.trial.status != db::TrialStatus::complete) continue;
      for (const db::SeriesRecord& s : store.series_of(t.trial.id)) {
        if (!s.json.is_object()) continue;
        std::vector<std::pair<std::string, std::vector<double>>> arrays;
        for (const auto& [key, v] : s.json.items()) {
          if (!v.is_array() || v.empty() || !v[0].is_number()) continue;
          std::vector<double> a;
          for (const auto& x : v) a.push_back(x.is_number() ? x.get<double>() : NAN);
          arrays.emplace_back(key, std::move(a));
        }
        if (arrays.size() < 2) continue;
        std::vector<std::string> keys;
        for (const auto& a : arrays) keys.push_back(a.first);
        const int x = trace_abscissa(keys);  // moved to the front, the others keep their order
        std::rotate(arrays.begin(), arrays.begin() + x, arrays.begin() + x + 1);
        std::vector<PlotSeries> series;
        for (size_t c = 1; c < arrays.size(); ++c)
          series.push_back({arrays[c].first, arrays[0].second, arrays[c].second, palette_color(int(c) - 1), true});
        plots << svg_plot({"point " + std::to_string(rows[k].point_id) + ", trial " + std::to_string(t.trial.id) + ": " + s.name,
                           arrays[0].first, s.name, false, 520, 300},
                          series);
        ++drawn;
      }
      break;  // one trial per point
    }
  }
  if (drawn == 0) o << "<p class=\"note\">No series stored for the best points' trials.</p>";
  else o << "<div class=\"plots\">" << plots.str() << "</div>";
}

}  // namespace

std::string report_html(const db::Store& store, const ReportOptions& options) {
  const std::vector<db::RankingRow> rows =
      options.studies.empty() ? store.ranking(-1) : store.ranking_of_studies(options.studies, -1);
  const std::vector<db::PointMeasurements> all_means = store.point_measurement_means();
  std::vector<db::PointMeasurements> means = all_means;  // the shown points'
  if (!options.studies.empty()) {
    std::set<std::int64_t> shown;
    for (const db::RankingRow& r : rows) shown.insert(r.point_id);
    std::erase_if(means, [&](const db::PointMeasurements& p) { return !shown.count(p.point_id); });
  }
  const std::string title = study_name(store) + (options.stage.empty() ? "" : ", stage " + options.stage);
  const std::set<std::string> criteria = scored_measurements(store);
  std::ostringstream o;
  const std::time_t now = std::time(nullptr);
  char when[32];
  std::strftime(when, sizeof when, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  o << "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>demcal report: "
    << html_escape(title) << "</title><style>" << kStyle << "</style></head><body>";
  o << "<h1>demcal report: " << html_escape(title) << "</h1><p class=\"note\">" << html_escape(store.path())
    << ", written " << when << ".";
  if (!options.stage.empty())
    o << " The ranking, the matrix, the costs, the responses and the traces are this stage's points, ranked among "
         "themselves; the trial counts and the failures are the whole store's.";
  o << "</p>";
  counts_section(o, store);
  ranking_section(o, rows, options.top);
  matrix_section(o, store, rows);
  calibrated_parameters_section(o, store, rows, all_means, options.top);  // earlier stages fitted them
  least_squares_section(o, store);
  conditions_section(o, store);
  cost_section(o, rows);
  o << speed_error_html(speed_error_of_store(store, options.max_error), criteria, options.max_speed_error_plots);
  response_section(o, means, rows, criteria, options.max_measurements,
                   fidelity_level_names(store));
  failures_section(o, store);
  traces_section(o, store, rows, options.traced_points);
  o << "</body></html>\n";
  return o.str();
}

}  // namespace demcal::calibration
