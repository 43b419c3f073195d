#include "calibration/analysis/speed_error.hpp"

#include "calibration/analysis/student_t.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <set>
#include <sstream>

#include "db/store.hpp"

namespace demcal::calibration {

using nlohmann::json;

std::vector<std::size_t> pareto_front(const std::vector<std::pair<double, double>>& ce) {
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < ce.size(); ++i) {
    bool dominated = false;
    for (std::size_t j = 0; j < ce.size() && !dominated; ++j)
      dominated = j != i && ce[j].first <= ce[i].first && ce[j].second <= ce[i].second &&
                  (ce[j].first < ce[i].first || ce[j].second < ce[i].second);
    if (!dominated) front.push_back(i);
  }
  std::stable_sort(front.begin(), front.end(), [&](std::size_t a, std::size_t b) { return ce[a].first < ce[b].first; });
  return front;
}

std::optional<std::size_t> cheapest_within(const std::vector<std::pair<double, double>>& ce, double max_error) {
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < ce.size(); ++i)
    if (ce[i].second <= max_error && (!best || ce[i].first < ce[*best].first)) best = i;
  return best;
}

namespace {

struct Stats {
  double mean = 0;
  std::optional<double> standard_error;  // needs two values
  int n = 0;
};

Stats stats_of(const std::vector<double>& v) {
  Stats s;
  s.n = int(v.size());
  if (v.empty()) return s;
  for (double x : v) s.mean += x;
  s.mean /= double(v.size());
  if (v.size() > 1) {
    double ss = 0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.standard_error = std::sqrt(ss / double(v.size() - 1) / double(v.size()));
  }
  return s;
}

// Half-width of the two-sided `confidence` t-interval of (mean_s - mean_r) / |mean_r|, with Welch's
// degrees of freedom; empty unless both have two values (and a spread or an exact zero is meant).
std::optional<double> welch_half_width(const Stats& s, const Stats& r, double confidence) {
  if (!s.standard_error || !r.standard_error || r.mean == 0) return std::nullopt;
  const double vs = *s.standard_error * *s.standard_error, vr = *r.standard_error * *r.standard_error;
  const double v = vs + vr;
  if (v == 0.0) return 0.0;
  const double dof = v * v / (vs * vs / (s.n - 1) + vr * vr / (r.n - 1));
  return student_t_quantile(0.5 + 0.5 * confidence, dof) * std::sqrt(v) / std::abs(r.mean);
}

std::string level_name(const std::vector<std::string>& names, int level) {
  return level < int(names.size()) && !names[std::size_t(level)].empty() ? names[std::size_t(level)]
                                                                         : "level " + std::to_string(level);
}

}  // namespace

SpeedErrorAnalysis speed_error(const std::vector<LevelTrial>& trials, const std::vector<std::string>& level_names,
                               double max_error) {
  SpeedErrorAnalysis out;
  out.max_error = max_error;
  out.level_names = level_names;
  std::set<int> levels;
  std::set<std::string> names;
  // level -> point -> measurement -> values over replicates
  std::map<int, std::map<std::string, std::map<std::string, std::vector<double>>>> values;
  struct Cost {
    int trials = 0, with_cpu = 0;
    double wall = 0, cpu = 0, particle_steps = 0;
  };
  std::map<int, Cost> cost;
  for (const LevelTrial& t : trials) {
    levels.insert(t.level);
    Cost& c = cost[t.level];
    ++c.trials;
    c.wall += t.wall_seconds;
    c.particle_steps += t.particle_steps;
    if (t.cpu_seconds) {
      ++c.with_cpu;
      c.cpu += *t.cpu_seconds;
    }
    for (const auto& [name, v] : t.values) {
      names.insert(name);
      values[t.level][t.point][name].push_back(v);
    }
  }
  if (!levels.count(0)) {
    out.note = "no complete trial at level 0 (the reference), so no level can be compared with it";
    return out;
  }
  if (levels.size() < 2) out.note = "only level 0 has complete trials: nothing to compare it with yet";
  for (const std::string& name : names) {
    MeasurementSpeedError m;
    m.measurement = name;
    for (int level : levels) {
      LevelRow row;
      row.level = level;
      row.name = level_name(level_names, level);
      const Cost& c = cost[level];
      row.trials = c.trials;
      row.wall_seconds = c.wall / c.trials;
      row.particle_steps = c.particle_steps / c.trials;
      // CPU time only where every trial of the level has one: a mean over some would mislead.
      if (c.with_cpu == c.trials) row.cpu_seconds = c.cpu / c.trials;
      double mean_sum = 0;
      int mean_points = 0;
      for (const auto& [point, by_name] : values[level]) {
        const auto here = by_name.find(name);
        if (here == by_name.end()) continue;
        const Stats s = stats_of(here->second);
        mean_sum += s.mean;
        ++mean_points;
        const auto ref_point = values[0].find(point);
        if (ref_point == values[0].end()) continue;
        const auto ref = ref_point->second.find(name);
        if (ref == ref_point->second.end()) continue;
        const Stats r = stats_of(ref->second);
        if (r.mean == 0) continue;
        const double e = std::abs(s.mean - r.mean) / std::abs(r.mean);
        if (!row.error || e >= *row.error) row.error_interval = welch_half_width(s, r, 0.95);
        row.error = std::max(row.error.value_or(0.0), e);
        if (r.standard_error)
          row.reference_noise = std::max(row.reference_noise.value_or(0.0), *r.standard_error / std::abs(r.mean));
      }
      if (mean_points > 0) row.mean = mean_sum / mean_points;
      m.levels.push_back(row);
    }
    std::vector<std::pair<double, double>> ce;
    std::vector<std::size_t> index;  // into m.levels, of rows with an error
    for (std::size_t k = 0; k < m.levels.size(); ++k)
      if (m.levels[k].error) {
        ce.push_back({m.levels[k].wall_seconds, *m.levels[k].error});
        index.push_back(k);
      }
    for (std::size_t i : pareto_front(ce)) m.levels[index[i]].pareto = true;
    if (const auto best = cheapest_within(ce, max_error)) m.cheapest_within = m.levels[index[*best]].level;
    out.measurements.push_back(std::move(m));
  }
  return out;
}

namespace {

bool has_column(db::Connection& c, const std::string& table, const std::string& column) {
  db::Statement q = c.prepare("SELECT count(*) FROM pragma_table_info('" + table + "') WHERE name = '" + column + "'");
  return q.step() && q.column_int64(0) > 0;
}

std::vector<std::string> stored_level_names(db::Connection& c) {
  // The study as stored: its scene files need not be where they were when the campaign ran.
  std::vector<std::string> names;
  db::Statement q = c.prepare("SELECT json FROM study ORDER BY id LIMIT 1");
  if (!q.step()) return names;
  const json study = json::parse(q.column_text(0), nullptr, false);
  if (!study.is_object() || !study.contains("fidelity") || !study["fidelity"].is_object()) return names;
  const json& levels = study["fidelity"].value("levels", json::array());
  for (const json& l : levels) names.push_back(l.is_object() ? l.value("name", std::string()) : std::string());
  return names;
}

}  // namespace

std::vector<std::string> fidelity_level_names(const db::Store& store) { return stored_level_names(store.connection()); }

std::string fidelity_level_label(const std::vector<std::string>& names, int level) {
  const std::string label = "level " + std::to_string(level);
  return level >= 0 && level < int(names.size()) && !names[std::size_t(level)].empty()
             ? label + " (" + names[std::size_t(level)] + ")"
             : label;
}

SpeedErrorAnalysis speed_error_of_store(const db::Store& store, double max_error) {
  db::Connection& c = store.connection();
  // Stores written before schema version 3 have no CPU time or particle-steps column; their
  // particle-steps are estimated as particles x steps.
  const bool v3 = has_column(c, "trials", "cpu_seconds");
  const std::string sql = std::string("SELECT t.id, t.fidelity, COALESCE(t.wall_seconds, 0), ") +
                          (v3 ? "t.cpu_seconds, COALESCE(t.particle_steps, t.particles * t.steps, 0), "
                              : "NULL, COALESCE(t.particles * t.steps, 0), ") +
                          "p.normal || ' ' || p.tangential || ' ' || p.adhesion || ' ' || p.rolling || ' ' || "
                          "p.parameters FROM trials AS t JOIN points AS p ON p.id = t.point_id "
                          "WHERE t.status = 'complete' ORDER BY t.id";
  std::map<std::int64_t, std::size_t> by_id;
  std::vector<LevelTrial> trials;
  {
    db::Statement q = c.prepare(sql);
    while (q.step()) {
      LevelTrial t;
      t.level = int(q.column_int64(1));
      t.wall_seconds = q.column_double(2);
      t.cpu_seconds = q.column_optional_double(3);
      t.particle_steps = q.column_double(4);
      t.point = q.column_text(5);
      by_id[q.column_int64(0)] = trials.size();
      trials.push_back(std::move(t));
    }
  }
  {
    db::Statement q = c.prepare(
        "SELECT m.trial_id, m.name, m.value FROM measurements AS m JOIN trials AS t ON t.id = m.trial_id "
        "WHERE t.status = 'complete' AND m.value IS NOT NULL");
    while (q.step()) {
      const auto it = by_id.find(q.column_int64(0));
      if (it != by_id.end()) trials[it->second].values[q.column_text(1)] = q.column_double(2);
    }
  }
  return speed_error(trials, stored_level_names(c), max_error);
}

json to_json(const SpeedErrorAnalysis& a) {
  json out = {{"max_error", a.max_error}, {"levels", a.level_names}, {"measurements", json::array()}};
  if (!a.note.empty()) out["note"] = a.note;
  auto opt = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  for (const MeasurementSpeedError& m : a.measurements) {
    json rows = json::array();
    for (const LevelRow& r : m.levels)
      rows.push_back({{"level", r.level},
                      {"name", r.name},
                      {"trials", r.trials},
                      {"wall_seconds", r.wall_seconds},
                      {"cpu_seconds", opt(r.cpu_seconds)},
                      {"particle_steps", r.particle_steps},
                      {"mean", opt(r.mean)},
                      {"error", opt(r.error)},
                      {"reference_noise", opt(r.reference_noise)},
                      {"error_interval_95", opt(r.error_interval)},
                      {"pareto", r.pareto}});
    out["measurements"].push_back({{"measurement", m.measurement},
                                   {"levels", rows},
                                   {"cheapest_within", m.cheapest_within ? json(*m.cheapest_within) : json(nullptr)}});
  }
  return out;
}

namespace {

std::string fixed(const std::optional<double>& v, int digits, double scale = 1.0) {
  if (!v) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << *v * scale;
  return o.str();
}

std::string general(double v) {
  std::ostringstream o;
  o << std::setprecision(4) << v;
  return o.str();
}

}  // namespace

void print_speed_error(std::ostream& out, const SpeedErrorAnalysis& a) {
  out << "speed against error, per measurement; error = |mean - mean(level 0)| / |mean(level 0)|, the largest over "
         "the design points; noise = standard error of level 0 / |mean(level 0)|; +-95 % = half-width of the 95 % t-interval of that difference (Welch, from the replicates); * = on the Pareto front of wall "
         "time against error\n";
  if (!a.note.empty()) out << a.note << '\n';
  std::string not_comparable;
  for (const MeasurementSpeedError& m : a.measurements) {
    // A measurement no level has an error for (level 0's mean is 0, or no level beside it) says
    // nothing about speed against error: name it once at the end instead of a table of dashes.
    if (std::none_of(m.levels.begin(), m.levels.end(), [](const LevelRow& r) { return r.level != 0 && r.error; })) {
      not_comparable += (not_comparable.empty() ? "" : ", ") + m.measurement;
      continue;
    }
    out << '\n' << m.measurement << '\n';
    out << "  " << std::left << std::setw(6) << "level" << std::setw(18) << "name" << std::right << std::setw(7)
        << "trials" << std::setw(10) << "wall s" << std::setw(10) << "cpu s" << std::setw(16) << "particle-steps"
        << std::setw(13) << "mean" << std::setw(10) << "error %" << std::setw(10) << "noise %" << std::setw(10) << "+-95 %" << "  front\n";
    for (const LevelRow& r : m.levels)
      out << "  " << std::left << std::setw(6) << r.level << std::setw(18) << r.name << std::right << std::setw(7)
          << r.trials << std::setw(10) << fixed(r.wall_seconds, 3) << std::setw(10) << fixed(r.cpu_seconds, 3)
          << std::setw(16) << general(r.particle_steps) << std::setw(13) << (r.mean ? general(*r.mean) : "-")
          << std::setw(10) << fixed(r.error, 2, 100) << std::setw(10) << fixed(r.reference_noise, 2, 100)
          << std::setw(10) << fixed(r.error_interval, 2, 100) << "  "
          << (r.pareto ? "*" : "") << '\n';
    out << "  cheapest within " << fixed(a.max_error, 1, 100) << " %: ";
    if (m.cheapest_within) {
      const auto row = std::find_if(m.levels.begin(), m.levels.end(),
                                    [&](const LevelRow& r) { return r.level == *m.cheapest_within; });
      out << "level " << row->level << " (" << row->name << "), " << fixed(row->wall_seconds, 3) << " s a trial";
      if (row->level != 0 && row->error && row->error_interval && *row->error <= *row->error_interval)
        out << "; its error cannot be told from replicate noise (95 % t-interval +-" << fixed(row->error_interval, 2, 100)
            << " %)";
      else if (row->level != 0 && row->error && row->reference_noise && *row->error < 2 * *row->reference_noise)
        out << "; its error is within twice the reference's noise";
    } else {
      out << "none (level 0 has no comparable value)";
    }
    out << '\n';
  }
  if (!not_comparable.empty())
    out << "\nno level to compare with level 0 (its mean is 0, or no other level has values): " << not_comparable << '\n';
}

}  // namespace demcal::calibration
